#include "ui/model/action_log.h"

#include <cstdio>

namespace manimo::ui {

std::string log_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void log_line(ActionLog& log, std::string line) {
  if (log.echo_stdout) {
    std::fputs(line.c_str(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);  // scripts and tests read it while the editor runs
  }
  log.lines.push_back(std::move(line));
}

void log_open(ActionLog& log, const std::string& path) { log_line(log, "open path=" + path); }
void log_build(ActionLog& log, int samples, double seconds) {
  log_line(log, "build samples=" + std::to_string(samples) + " seconds=" + log_number(seconds));
}
void log_ready(ActionLog& log, int spaces, double seconds) {
  log_line(log, "ready spaces=" + std::to_string(spaces) + " seconds=" + log_number(seconds));
}
void log_synthesize(ActionLog& log, double x, double y, int k) {
  log_line(log,
           "synthesize x=" + log_number(x) + " y=" + log_number(y) + " k=" + std::to_string(k));
}
void log_synthesize_point(ActionLog& log, const std::vector<double>& point, int k) {
  std::string coords;
  for (double c : point) coords += (coords.empty() ? "" : ",") + log_number(c);
  log_line(log, "synthesize point=" + coords + " k=" + std::to_string(k));
}
void log_preview(ActionLog& log, const std::string& sample_name) {
  log_line(log, "preview sample=" + sample_name);
}
void log_export(ActionLog& log, const std::string& path) { log_line(log, "export path=" + path); }
void log_cancel(ActionLog& log, const std::string& name) { log_line(log, "cancel name=" + name); }
void log_save(ActionLog& log, const std::string& path) { log_line(log, "save path=" + path); }
void log_screenshot(ActionLog& log, const std::string& path) {
  log_line(log, "screenshot path=" + path);
}
void log_error(ActionLog& log, const std::string& message) {
  log_line(log, "error message=" + message);
}
void log_note(ActionLog& log, const std::string& message) {
  log_line(log, "note message=" + message);
}

}  // namespace manimo::ui
