#include "solver/cli/flexible_report.h"

#include <algorithm>

namespace gimbal {

namespace {
void print_frequencies(const char* what, const VecX& hz, int shown, std::FILE* out) {
  std::fprintf(out, "    %s (Hz):", what);
  for (int i = 0; i < std::min<int>(shown, static_cast<int>(hz.size())); ++i) std::fprintf(out, " %.4g", hz[i]);
  if (hz.size() > shown) std::fprintf(out, " ... (%d in all)", static_cast<int>(hz.size()));
  if (hz.size() == 0) std::fprintf(out, " none");
  std::fprintf(out, "\n");
}
}  // namespace

void print_flexible_bodies(const Model& model, std::FILE* out) {
  for (const Body& b : model.bodies) {
    if (!b.flexible) continue;
    const flex::ModalBody& f = *b.flexible;
    std::fprintf(out, "flexible body '%s': %s, %d nodes, %zu elements, %d modes%s\n", b.name.c_str(),
                 f.source.c_str(), f.num_nodes(), f.geometry.elements.size(), f.num_modes(),
                 b.flexible_geometric_stiffening ? ", geometric stiffening" : "");
    std::fprintf(out, "    mass %.6g kg, first moment about the frame |S0| = %.3g kg m, inertia diagonal %.6g %.6g %.6g kg m^2\n",
                 f.inertia.mass, f.inertia.S0.norm(), f.inertia.J0(0, 0), f.inertia.J0(1, 1), f.inertia.J0(2, 2));
    print_frequencies("kept", f.frequencies_hz(), 12, out);
    print_frequencies("computed, not kept", f.dropped_frequencies_hz(), 6, out);
  }
}

}  // namespace gimbal
