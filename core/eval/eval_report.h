// The JSON report of `manimo eval` and its one-screen text summary.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/eval/evaluation.h"

namespace manimo {

nlohmann::json eval_report_json(const EvalReport& report);

// A few lines: the totals and the checks of issue 9's "done when" list that apply.
std::string eval_summary_text(const EvalReport& report);

}  // namespace manimo
