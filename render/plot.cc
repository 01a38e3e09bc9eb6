#include "render/plot.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "render/image.h"
#include "render/video.h"

namespace gimbal::render {
namespace fs = std::filesystem;

namespace {
// A gnuplot string literal (single quotes: only '' needs escaping).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c != '\n') out += c;
  }
  return out + "'";
}

// Run directories written before model.json had "columns": the unit from the column's suffix.
ColumnInfo guess(const std::string& column) {
  if (column == "t") return {"s", "time"};
  const size_t dot = column.rfind('.');
  const std::string c = dot == std::string::npos ? column : column.substr(dot + 1);
  if (c == "fx" || c == "fy" || c == "fz") return {"N", "force"};
  if (c == "tx" || c == "ty" || c == "tz") return {"N m", "torque"};
  if (c == "vx" || c == "vy" || c == "vz") return {"m/s", "velocity"};
  if (c == "wx" || c == "wy" || c == "wz") return {"rad/s", "angular velocity"};
  if (c == "x" || c == "y" || c == "z") return {"m", "position"};
  if (column == "kinetic" || column == "potential" || column == "total") return {"J", "energy"};
  return {"", ""};
}

const Table* table_with(const RunData& run, const std::string& column) {
  if (run.outputs && run.outputs->find(column) >= 0) return &*run.outputs;
  if (run.trajectory.find(column) >= 0) return &run.trajectory;
  return nullptr;
}

[[noreturn]] void unknown_columns(const RunData& run, const std::string& missing) {
  std::string known;
  auto list = [&](const Table& t) {
    for (int i = 0; i < t.cols() && i < 40; ++i) known += (known.empty() ? "" : " ") + t.columns[i];
    if (t.cols() > 40) known += " ...";
  };
  if (run.outputs) list(*run.outputs);
  known += " | trajectory.csv: ";
  list(run.trajectory);
  throw InputError("plot: no column " + missing + " in outputs.csv or trajectory.csv; outputs.csv: " + known);
}
}  // namespace

ColumnInfo column_info(const RunData& run, const std::string& column) {
  const auto it = run.columns.find(column);
  return it != run.columns.end() ? it->second : guess(column);
}

std::string column_label(const RunData& run, const std::string& column) {
  const ColumnInfo c = column_info(run, column);
  return c.unit.empty() ? column : column + " (" + c.unit + ")";
}

PlotData plot_data(const RunData& run, const PlotOptions& o) {
  if (o.y.empty()) throw InputError("plot: no --y columns");
  PlotData d;
  d.columns.push_back(o.x);
  d.columns.insert(d.columns.end(), o.y.begin(), o.y.end());
  std::string missing;
  std::vector<std::pair<const Table*, int>> src;
  int rows = -1;
  for (const auto& c : d.columns) {
    const Table* t = table_with(run, c);
    if (!t) {
      missing += (missing.empty() ? "" : ", ") + c;
      continue;
    }
    src.emplace_back(t, t->find(c));
    rows = rows < 0 ? t->rows : std::min(rows, t->rows);
  }
  if (!missing.empty()) unknown_columns(run, missing);
  for (int r = 0; r < rows; ++r) {
    // Rows of the two files belong together only at the same time (a truncated file ends earlier).
    if (run.outputs && run.outputs->rows > r && std::abs(run.outputs->at(r, 0) - run.trajectory.at(r, 0)) > 1e-9)
      throw RenderError(run.outputs->file.string() + ": row " + std::to_string(r + 2) + " is not at the time of trajectory.csv's");
    std::vector<double> row;
    for (const auto& [t, c] : src) row.push_back(t->at(r, c));
    d.rows.push_back(std::move(row));
  }
  return d;
}

std::string plot_script(const RunData& run, const PlotOptions& o, const std::string& stem) {
  std::ostringstream s;
  // The folder of this script (ARG0), so that it runs from anywhere: gnuplot path/to/<stem>.gp.
  s << "here = '.'\n"
    << "if (exists('ARG0') && strlen(ARG0) > 0) { p = 0; do for [i = 1:strlen(ARG0)] { if (ARG0[i:i] eq '/') { p = i } }; "
       "if (p > 1) { here = ARG0[1:p-1] } else { if (p == 1) { here = '/' } } }\n"
    << "set terminal pngcairo size " << o.width << "," << o.height << " enhanced font 'DejaVu Sans,12' linewidth 1.5\n"
    << "set output here.'/" << stem << ".png'\n"
    << "set datafile separator ','\n"
    << "set title " << quoted(o.title) << " noenhanced\n"
    << "set xlabel " << quoted(column_label(run, o.x)) << " noenhanced\n";
  // One unit: the y axis says it. Two: the second on the right-hand axis. More: the key says each.
  std::vector<std::string> units;
  for (const auto& y : o.y) {
    const std::string u = column_info(run, y).unit;
    if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
  }
  auto axis_label = [&](const std::string& unit) {
    std::string q;
    for (const auto& y : o.y)
      if (column_info(run, y).unit == unit) q = q.empty() || q == column_info(run, y).quantity ? column_info(run, y).quantity : "value";
    if (q.empty()) q = "value";
    return unit.empty() ? q : q + " (" + unit + ")";
  };
  if (units.size() <= 2) s << "set ylabel " << quoted(axis_label(units[0])) << " noenhanced\n";
  if (units.size() == 2) s << "set y2label " << quoted(axis_label(units[1])) << " noenhanced\nset y2tics\nset ytics nomirror\n";
  s << "set grid lc rgb '#d0d0d0'\nset key outside right top noenhanced\nset border lw 1\n"
    << "set linetype 1 lc rgb '#3369b8' lw 2\nset linetype 2 lc rgb '#ec8c2b' lw 2\nset linetype 3 lc rgb '#4ca654' lw 2\n"
    << "set linetype 4 lc rgb '#c83838' lw 2\nset linetype 5 lc rgb '#8561b3' lw 2\nset linetype 6 lc rgb '#b39447' lw 2\n"
    << "plot ";
  for (size_t i = 0; i < o.y.size(); ++i) {
    const bool right = units.size() == 2 && column_info(run, o.y[i]).unit == units[1];
    s << (i ? ", \\\n     " : "") << "here.'/" << stem << ".csv' skip 1 using 1:" << i + 2 << (right ? " axes x1y2" : "")
      << " with lines title " << quoted(column_label(run, o.y[i]));
  }
  s << "\n";
  return s.str();
}

fs::path make_plot(const RunData& run, const PlotOptions& options) {
  PlotOptions o = options;
  if (o.title.empty()) o.title = run.name;
  if (o.name.empty())
    for (const auto& y : o.y) o.name += (o.name.empty() ? "" : "+") + y;
  const PlotData data = plot_data(run, o);
  const fs::path dir = o.out_dir.empty() ? run.dir / "plots" : o.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw RenderError(dir.string() + ": cannot create folder (" + ec.message() + ")");
  const fs::path png = dir / (o.name + ".png"), gp = dir / (o.name + ".gp"), csv = dir / (o.name + ".csv");
  {
    std::ofstream f(csv);
    for (size_t i = 0; i < data.columns.size(); ++i) f << (i ? "," : "") << data.columns[i];
    f << "\n";
    char buf[32];
    for (const auto& row : data.rows) {
      for (size_t i = 0; i < row.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%.17g", row[i]);
        f << (i ? "," : "") << buf;
      }
      f << "\n";
    }
    f.close();
    if (!f) {
      fs::remove(csv, ec);
      throw RenderError(csv.string() + ": cannot write (" + std::strerror(errno) + ")");
    }
  }
  {
    std::ofstream f(gp);
    f << plot_script(run, o, o.name);
    f.close();  // a full disk shows here, not when gnuplot reads half a script
    if (!f) {
      fs::remove(gp, ec);
      throw RenderError(gp.string() + ": cannot write (" + std::strerror(errno) + ")");
    }
  }
  const ProcessResult r = run_process({"gnuplot", gp.string()}, "install gnuplot: sudo apt-get install gnuplot-nox");
  if (r.exit_code != 0 || !fs::exists(png)) {
    fs::remove(png, ec);  // no broken plot left behind
    throw RenderError(gp.string() + ": gnuplot failed (exit " + std::to_string(r.exit_code) + "): " + r.output);
  }
  try {  // gnuplot says nothing when the disk fills while it writes the PNG
    uint32_t w = 0, h = 0;
    check_png_complete(png, &w, &h);
  } catch (const RenderError& e) {
    fs::remove(png, ec);
    throw RenderError(std::string(e.what()) + " (gnuplot's output; is the disk full?)");
  }
  return png;
}

}  // namespace gimbal::render
