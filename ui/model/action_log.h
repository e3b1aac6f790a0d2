// The `--log` action lines: one line per user action, for users' scripts and for tests.
// `open path=...`, `build samples=... seconds=...`, `synthesize x=... y=... k=...`,
// `synthesize point=A,B,C k=...` (a space with d >= 3), `preview sample=NAME`, `export path=...`,
// `save path=...`, `space name=...` (the space shown changed), `pin name=... x=... y=...`, `save
// path=...`, `cancel name=...`, `error message=...`.
#pragma once
#include <string>
#include <vector>

namespace manimo::ui {

// Keeps every line (tests read `lines`); prints each to stdout when echo_stdout is set.
struct ActionLog {
  bool echo_stdout = false;
  std::vector<std::string> lines;
};

void log_line(ActionLog& log, std::string line);
void log_open(ActionLog& log, const std::string& path);
void log_build(ActionLog& log, int samples, double seconds);
// `ready spaces=N seconds=S`: every start-up space of the demo is there, S after opening it.
void log_ready(ActionLog& log, int spaces, double seconds);
void log_synthesize(ActionLog& log, double x, double y, int k);
void log_synthesize_point(ActionLog& log, const std::vector<double>& point, int k);
void log_preview(ActionLog& log, const std::string& sample_name);
void log_export(ActionLog& log, const std::string& path);
void log_cancel(ActionLog& log, const std::string& name);  // `cancel name=...`: a build
void log_save(ActionLog& log, const std::string& path);    // `save path=...`: a space file
void log_screenshot(ActionLog& log, const std::string& path);
void log_error(ActionLog& log, const std::string& message);
void log_note(ActionLog& log, const std::string& message);

// Numbers as the log prints them: shortest form that round-trips to 6 significant digits.
std::string log_number(double v);

}  // namespace manimo::ui
