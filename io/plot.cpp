#include "io/plot.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"

namespace rockdem::io {

bool plot_csv(const PlotSpec& spec) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) return false;
  const std::string tmp = temporary_path_for(spec.png_path) + ".png";
  std::ostringstream g;
  g << "set terminal pngcairo size 1000,650 noenhanced font 'sans,11'\n"
    << "set output '" << tmp << "'\n"
    << "set datafile separator ','\n"
    << "set key top left box opaque\nset grid\n"
    << "set title '" << spec.title << "'\n"
    << "set xlabel '" << spec.x_label << "'\nset ylabel '" << spec.y_label << "'\n";
  bool right = false;
  for (const auto& s : spec.series) right |= s.right_axis;
  if (right) g << "set y2label '" << spec.y2_label << "'\nset y2tics\nset ytics nomirror\n";
  if (spec.equal_axes) g << "set size ratio -1\n";
  if (!spec.x_range.empty()) g << "set xrange [" << spec.x_range << "]\n";
  if (!spec.y_range.empty()) g << "set yrange [" << spec.y_range << "]\n";
  g << "plot ";
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const auto& s = spec.series[k];
    const double ys = s.right_axis ? spec.y2_scale : spec.y_scale;
    std::ostringstream x, y;
    x << "($" << s.x_column << "*" << spec.x_scale << ")";
    y << "($" << s.y_column << "*" << ys << ")";
    g << (k ? ", " : "") << "'" << spec.csv_path << "' skip 1 using "
      << (s.x_expression.empty() ? x.str() : s.x_expression) << ":"
      << (s.y_expression.empty() ? y.str() : s.y_expression)
      << (s.points ? " with points pt 7 ps 0.6" : " with lines lw 2") << " title '" << s.title
      << "'" << (s.right_axis ? " axes x1y2" : "");
  }
  g << "\n";
  FILE* pipe = popen("gnuplot 2>/dev/null", "w");
  if (!pipe) return false;
  const std::string script = g.str();
  std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::filesystem::remove(tmp);
    return false;
  }
  commit_temporary(tmp, spec.png_path);
  return true;
}

}  // namespace rockdem::io
