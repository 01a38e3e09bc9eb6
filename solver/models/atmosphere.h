#pragma once
// The U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), from −5 km to 86 km geometric altitude:
// the seven layers of linear molecular-scale temperature in geopotential altitude H, pressure by
// the hydrostatic equation in each layer, density by the perfect-gas law (docs/method.md §8.2).
// A pure function; no state, no allocation.
namespace gimbal::models {

struct AtmosphereState {
  double geopotential_altitude = 0;  // H (m'), H = r0 z / (r0 + z)
  double temperature = 0;            // T (K): molecular-scale temperature T_M (= kinetic T below 80 km)
  double pressure = 0;               // p (Pa)
  double density = 0;                // ρ (kg/m³)
  double speed_of_sound = 0;         // a = sqrt(γ R T) (m/s)
  bool valid = false;                // false outside [−5 km, 86 km]: the fields hold the end values
};

// Constants of the standard.
namespace usa1976 {
constexpr double kG0 = 9.80665;           // m/s², also the m²/(s² m') of geopotential
constexpr double kRstar = 8.31432;        // J/(mol K), gas constant as the standard defines it
constexpr double kM0 = 28.9644e-3;        // kg/mol, sea-level mean molar mass
constexpr double kR = kRstar / kM0;       // 287.0531 J/(kg K)
constexpr double kGamma = 1.4;            // ratio of specific heats
constexpr double kEarthRadius = 6356766;  // r0 (m), the radius for geopotential altitude
constexpr double kMinAltitude = -5000;    // m, geometric
constexpr double kMaxAltitude = 86000;    // m, geometric (H = 84 852.0 m')
}  // namespace usa1976

// The atmosphere at geometric altitude z (m above mean sea level).
AtmosphereState atmosphere_1976(double z);

// Geometric ↔ geopotential altitude for the standard's r0: H = r0 z/(r0 + z), z = r0 H/(r0 − H).
double geopotential_from_geometric(double z);
double geometric_from_geopotential(double H);

}  // namespace gimbal::models
