#include "runtime/report/verdict_text.h"

namespace crazysim::rt::report {

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "pass";
    case Verdict::Fail:
      return "fail";
    case Verdict::XFail:
      return "xfail";
    case Verdict::Error:
      return "error";
  }
  return "error";
}

std::optional<Verdict> parse_verdict(const std::string& text) {
  for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::XFail, Verdict::Error})
    if (text == verdict_text(v)) return v;
  return std::nullopt;
}

}  // namespace crazysim::rt::report
