#include "runtime/report/json_report.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "runtime/report/run_order.h"
#include "runtime/report/seed_statistics.h"
#include "runtime/report/verdict_text.h"

namespace crazysim::rt::report {
namespace {

using Json = nlohmann::ordered_json;

// Rounds to `decimals` places so that tiny last-bit differences never reach the bytes;
// non-finite values become null. -0 prints as 0.
Json fixed(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0) r = 0;  // no "-0.0"
  return r;
}

Json fixed(const std::optional<double>& v, int decimals) {
  return v ? fixed(*v, decimals) : Json(nullptr);
}

const char* severity_text(dsl::Diagnostic::Severity s) {
  switch (s) {
    case dsl::Diagnostic::Severity::Error:
      return "error";
    case dsl::Diagnostic::Severity::Warning:
      return "warning";
    case dsl::Diagnostic::Severity::Note:
      return "note";
  }
  return "error";
}

Json expectation_json(const ExpectationResult& e) {
  Json j;
  j["name"] = e.name;
  j["line"] = e.line;
  j["text"] = e.text;
  j["verdict"] = verdict_text(e.verdict);
  j["margin"] = fixed(e.margin, 6);
  j["unit"] = e.unit;
  j["worst_time_s"] = fixed(e.worst_time_s, 6);
  j["worst_drones"] = e.worst_drones;
  j["must_fail"] = e.must_fail;
  j["seed_share"] = fixed(e.seed_share, 6);
  j["vacuous"] = e.vacuous;
  if (!e.note.empty()) j["note"] = e.note;
  return j;
}

Json statistic_json(const SeedStatistic& s) {
  Json j;
  j["file"] = s.file;
  j["group"] = s.group;
  j["name"] = s.name;
  j["line"] = s.line;
  j["text"] = s.text;
  j["share"] = fixed(s.share, 6);
  j["verdict"] = verdict_text(s.verdict);
  j["seeds"] = s.seeds;
  j["satisfied"] = s.satisfied;
  j["required"] = s.required;
  j["unit"] = s.unit;
  j["worst_margin"] = fixed(s.worst_margin, 6);
  j["worst_seed"] = s.worst_seed ? Json(*s.worst_seed) : Json(nullptr);
  j["median_margin"] = fixed(s.median_margin, 6);
  j["outcomes"] = Json::array();
  for (const auto& o : s.outcomes)
    j["outcomes"].push_back({{"seed", o.seed},
                             {"variant", o.variant},
                             {"verdict", verdict_text(o.verdict)},
                             {"margin", fixed(o.margin, 6)}});
  return j;
}

Json event_json(const Event& e) {
  Json j;
  j["time_s"] = fixed(e.time_s, 6);
  j["drone"] = e.drone;
  j["kind"] = e.kind;
  j["detail"] = e.detail;
  return j;
}

Json diagnostic_json(const dsl::Diagnostic& d) {
  Json j;
  j["severity"] = severity_text(d.severity);
  j["file"] = d.file;
  j["line"] = d.where.line;
  j["col"] = d.where.col;
  j["end_col"] = d.where.end_col;
  j["message"] = d.message;
  j["help"] = d.help;
  j["source_line"] = d.source_line;
  return j;
}

Json link_json(const LinkStats& l) {
  Json j;
  j["sent"] = l.sent;
  j["delivered"] = l.delivered;
  j["retried"] = l.retried;
  j["lost"] = l.lost;
  j["latency_histogram_ms"] = l.latency_histogram_ms;
  return j;
}

Json radio_json(const RadioStats& s) {
  Json j;
  j["drone"] = s.drone;
  j["radio"] = s.radio;
  j["uplink"] = link_json(s.uplink);
  j["downlink"] = link_json(s.downlink);
  return j;
}

Json run_json(const RunResult& r) {
  Json j;
  j["file"] = r.file;
  j["title"] = r.title;
  j["variant"] = r.variant;
  j["seed"] = r.seed;
  j["verdict"] = verdict_text(r.verdict);
  j["drones"] = r.drones;
  j["sim_time_s"] = fixed(r.sim_time_s, 6);
  j["expectations"] = Json::array();
  for (const auto& e : r.expectations) j["expectations"].push_back(expectation_json(e));
  j["events"] = Json::array();
  for (const auto& e : r.events) j["events"].push_back(event_json(e));
  j["diagnostics"] = Json::array();
  for (const auto& d : r.diagnostics) j["diagnostics"].push_back(diagnostic_json(d));
  j["radio"] = Json::array();
  for (const auto& s : r.radio) j["radio"].push_back(radio_json(s));
  // Only runs whose drones printed have a console (reports stay as they were otherwise).
  if (!r.console.empty()) {
    j["console"] = Json::array();
    for (const auto& c : r.console) {
      Json d;
      d["drone"] = c.drone;
      d["lines"] = Json::array();
      for (const auto& l : c.lines)
        d["lines"].push_back({{"t_s", fixed(l.time_s, 3)}, {"text", l.text}});
      if (c.dropped) d["dropped"] = c.dropped;
      j["console"].push_back(std::move(d));
    }
  }
  j["timing"] = {{"wall_s", fixed(r.timing.wall_s, 3)}, {"rtf", fixed(r.timing.rtf, 3)}};
  return j;
}

// Typed field access that reports the path of what is missing or wrong.
struct Reader {
  std::string error;

  const Json* field(const Json& obj, const char* key, const std::string& where) {
    if (!obj.is_object() || !obj.contains(key)) {
      fail(where + ": missing \"" + key + "\"");
      return nullptr;
    }
    return &obj[key];
  }
  void fail(const std::string& message) {
    if (error.empty()) error = message;
  }
  std::string str(const Json& obj, const char* key, const std::string& where) {
    const Json* v = field(obj, key, where);
    if (!v) return "";
    if (!v->is_string()) {
      fail(where + ": \"" + key + "\" is not a string");
      return "";
    }
    return v->get<std::string>();
  }
  double num(const Json& obj, const char* key, const std::string& where) {
    const Json* v = field(obj, key, where);
    if (!v) return 0;
    if (v->is_null()) return NAN;
    if (!v->is_number()) {
      fail(where + ": \"" + key + "\" is not a number");
      return 0;
    }
    return v->get<double>();
  }
  std::optional<double> opt_num(const Json& obj, const char* key, const std::string& where) {
    const Json* v = field(obj, key, where);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_number()) {
      fail(where + ": \"" + key + "\" is not a number");
      return std::nullopt;
    }
    return v->get<double>();
  }
  long long integer(const Json& obj, const char* key, const std::string& where) {
    const Json* v = field(obj, key, where);
    if (!v) return 0;
    if (!v->is_number_integer()) {
      fail(where + ": \"" + key + "\" is not an integer");
      return 0;
    }
    return v->get<long long>();
  }
  const Json& array(const Json& obj, const char* key, const std::string& where) {
    static const Json empty = Json::array();  // const: shared read-only default
    const Json* v = field(obj, key, where);
    if (!v) return empty;
    if (!v->is_array()) {
      fail(where + ": \"" + key + "\" is not an array");
      return empty;
    }
    return *v;
  }
  std::uint64_t count(const Json& obj, const char* key, const std::string& where) {
    const Json* v = field(obj, key, where);
    if (!v) return 0;
    if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<long long>() >= 0)) {
      fail(where + ": \"" + key + "\" is not a count");
      return 0;
    }
    return v->get<std::uint64_t>();
  }
  LinkStats link(const Json& obj, const char* key, const std::string& where) {
    LinkStats l;
    const Json* v = field(obj, key, where);
    if (!v) return l;
    const std::string w = where + "." + key;
    l.sent = count(*v, "sent", w);
    l.delivered = count(*v, "delivered", w);
    l.retried = count(*v, "retried", w);
    l.lost = count(*v, "lost", w);
    const Json& h = array(*v, "latency_histogram_ms", w);
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (!h[i].is_number_unsigned() && !(h[i].is_number_integer() && h[i].get<long long>() >= 0))
        fail(w + ".latency_histogram_ms[" + std::to_string(i) + "] is not a count");
      else
        l.latency_histogram_ms.push_back(h[i].get<std::uint64_t>());
    }
    return l;
  }
  Verdict verdict(const Json& obj, const std::string& where) {
    std::string text = str(obj, "verdict", where);
    auto v = parse_verdict(text);
    if (!v) {
      fail(where + ": unknown verdict \"" + text + "\"");
      return Verdict::Error;
    }
    return *v;
  }
};

RunResult parse_run(const Json& j, const std::string& where, Reader& in) {
  RunResult r;
  r.file = in.str(j, "file", where);
  r.title = in.str(j, "title", where);
  r.variant = in.str(j, "variant", where);
  const Json* seed = in.field(j, "seed", where);
  if (seed && seed->is_number_unsigned())
    r.seed = seed->get<std::uint64_t>();
  else if (seed && seed->is_number_integer() && seed->get<long long>() >= 0)
    r.seed = static_cast<std::uint64_t>(seed->get<long long>());
  else if (seed)
    in.fail(where + ": \"seed\" is not an unsigned integer");
  r.verdict = in.verdict(j, where);
  r.drones = static_cast<int>(in.integer(j, "drones", where));
  r.sim_time_s = in.num(j, "sim_time_s", where);
  const Json& exps = in.array(j, "expectations", where);
  for (std::size_t i = 0; i < exps.size(); ++i) {
    std::string w = where + ".expectations[" + std::to_string(i) + "]";
    const Json& e = exps[i];
    ExpectationResult x;
    x.name = in.str(e, "name", w);
    x.line = static_cast<int>(in.integer(e, "line", w));
    x.text = in.str(e, "text", w);
    x.verdict = in.verdict(e, w);
    x.margin = in.opt_num(e, "margin", w);
    x.unit = in.str(e, "unit", w);
    x.worst_time_s = in.opt_num(e, "worst_time_s", w);
    for (const auto& d : in.array(e, "worst_drones", w))
      if (d.is_string()) x.worst_drones.push_back(d.get<std::string>());
    if (e.contains("note") && e["note"].is_string()) x.note = e["note"].get<std::string>();
    // Added later in schema 1: absent in older reports.
    if (e.is_object() && e.contains("must_fail")) {
      if (e["must_fail"].is_boolean())
        x.must_fail = e["must_fail"].get<bool>();
      else
        in.fail(w + ": \"must_fail\" is not true or false");
    }
    if (e.is_object() && e.contains("seed_share")) x.seed_share = in.opt_num(e, "seed_share", w);
    if (e.is_object() && e.contains("vacuous")) {
      if (e["vacuous"].is_boolean())
        x.vacuous = e["vacuous"].get<bool>();
      else
        in.fail(w + ": \"vacuous\" is not true or false");
    }
    if (x.verdict == Verdict::Empty)
      in.fail(w + ": \"empty\" is a run's verdict, not an expectation's");
    r.expectations.push_back(std::move(x));
  }
  const Json& events = in.array(j, "events", where);
  for (std::size_t i = 0; i < events.size(); ++i) {
    std::string w = where + ".events[" + std::to_string(i) + "]";
    Event ev;
    ev.time_s = in.num(events[i], "time_s", w);
    ev.drone = in.str(events[i], "drone", w);
    ev.kind = in.str(events[i], "kind", w);
    ev.detail = in.str(events[i], "detail", w);
    r.events.push_back(std::move(ev));
  }
  const Json& diags = in.array(j, "diagnostics", where);
  for (std::size_t i = 0; i < diags.size(); ++i) {
    std::string w = where + ".diagnostics[" + std::to_string(i) + "]";
    const Json& d = diags[i];
    dsl::Diagnostic diag;
    std::string sev = in.str(d, "severity", w);
    diag.severity = sev == "warning" ? dsl::Diagnostic::Severity::Warning
                    : sev == "note"  ? dsl::Diagnostic::Severity::Note
                                     : dsl::Diagnostic::Severity::Error;
    diag.file = in.str(d, "file", w);
    diag.where.line = static_cast<int>(in.integer(d, "line", w));
    diag.where.col = static_cast<int>(in.integer(d, "col", w));
    diag.where.end_col = static_cast<int>(in.integer(d, "end_col", w));
    diag.message = in.str(d, "message", w);
    diag.help = in.str(d, "help", w);
    diag.source_line = in.str(d, "source_line", w);
    r.diagnostics.push_back(std::move(diag));
  }
  // Reports written before the radio counters have none: an empty list.
  if (j.is_object() && j.contains("radio")) {
    const Json& radio = in.array(j, "radio", where);
    for (std::size_t i = 0; i < radio.size(); ++i) {
      std::string w = where + ".radio[" + std::to_string(i) + "]";
      RadioStats s;
      s.drone = in.str(radio[i], "drone", w);
      s.radio = static_cast<int>(in.integer(radio[i], "radio", w));
      s.uplink = in.link(radio[i], "uplink", w);
      s.downlink = in.link(radio[i], "downlink", w);
      r.radio.push_back(std::move(s));
    }
  }
  if (j.is_object() && j.contains("console")) {
    const Json& console = in.array(j, "console", where);
    for (std::size_t i = 0; i < console.size(); ++i) {
      std::string w = where + ".console[" + std::to_string(i) + "]";
      DroneConsole c;
      c.drone = in.str(console[i], "drone", w);
      const Json& lines = in.array(console[i], "lines", w);
      for (std::size_t k = 0; k < lines.size(); ++k) {
        const std::string lw = w + ".lines[" + std::to_string(k) + "]";
        c.lines.push_back({in.num(lines[k], "t_s", lw), in.str(lines[k], "text", lw)});
      }
      if (console[i].is_object() && console[i].contains("dropped"))
        c.dropped = static_cast<std::uint64_t>(in.integer(console[i], "dropped", w));
      r.console.push_back(std::move(c));
    }
  }
  const Json* timing = in.field(j, "timing", where);
  if (timing) {
    r.timing.wall_s = in.num(*timing, "wall_s", where + ".timing");
    r.timing.rtf = in.num(*timing, "rtf", where + ".timing");
  }
  return r;
}

}  // namespace

std::string json_report(const std::vector<RunResult>& runs, const SuiteManifest* suite) {
  Json root;
  root["schema"] = kJsonSchema;
  root["crazysim"] = CRAZYSIM_VERSION;
  if (suite) {
    Json m;
    m["shard"] = std::to_string(suite->shard_index) + "/" + std::to_string(suite->shard_count);
    m["inputs"] = suite->inputs;
    if (!suite->hashes.empty()) {
      Json h = Json::object();
      for (std::size_t i = 0; i < suite->inputs.size() && i < suite->hashes.size(); ++i)
        h[suite->inputs[i]] = suite->hashes[i];
      m["hashes"] = std::move(h);
    }
    if (!suite->split.empty()) m["split"] = suite->split;
    if (!suite->selection.empty()) m["selection"] = suite->selection;
    root["suite"] = std::move(m);
    root["incomplete"] = suite->incomplete;
    if (suite->incomplete) {
      Json i;
      i["signal"] = suite->interrupted_by;
      i["not_flown"] = Json::array();
      for (const auto& r : suite->not_flown)
        i["not_flown"].push_back({{"file", r.file}, {"variant", r.variant}, {"seed", r.seed}});
      root["interrupted"] = std::move(i);
    }
  }
  root["scenarios"] = Json::array();
  for (std::size_t i : report_order(runs)) root["scenarios"].push_back(run_json(runs[i]));
  // Derived from the runs (a reader recomputes them): statistical expectations over seeds.
  root["statistics"] = Json::array();
  for (const auto& st : seed_statistics(runs)) root["statistics"].push_back(statistic_json(st));
  return root.dump(2) + "\n";
}

std::string syntax_json_report(const std::vector<SyntaxCheck>& files) {
  Json root;
  root["schema"] = kJsonSchema;
  root["crazysim"] = CRAZYSIM_VERSION;
  root["mode"] = "syntax";
  root["files"] = Json::array();
  for (const SyntaxCheck& f : files) {
    Json j;
    j["file"] = f.file;
    j["verdict"] = f.ok ? "ok" : "error";
    j["variants"] = f.variants;
    j["diagnostics"] = Json::array();
    for (const auto& d : f.diagnostics) j["diagnostics"].push_back(diagnostic_json(d));
    root["files"].push_back(std::move(j));
  }
  return root.dump(2) + "\n";
}

ParsedJsonReport parse_json_report(const std::string& text) {
  ParsedJsonReport out;
  Json root = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) {
    out.error = "not valid JSON";
    return out;
  }
  if (!root.is_object() || !root.contains("schema") || !root["schema"].is_number_integer()) {
    out.error = "not a crazysim report (no \"schema\")";
    return out;
  }
  if (root["schema"].get<long long>() != kJsonSchema) {
    out.error = "report schema " + std::to_string(root["schema"].get<long long>()) +
                " is not supported (this crazysim reads schema " + std::to_string(kJsonSchema) +
                ")";
    return out;
  }
  Reader in;
  out.version = in.str(root, "crazysim", "report");
  if (root.contains("suite")) {
    const Json& m = root["suite"];
    SuiteManifest suite;
    bool ok = m.is_object() && m.contains("shard") && m["shard"].is_string() &&
              m.contains("inputs") && m["inputs"].is_array();
    if (ok) {
      const std::string k_n = m["shard"].get<std::string>();
      const auto slash = k_n.find('/');
      char* end = nullptr;
      suite.shard_index = static_cast<int>(std::strtol(k_n.c_str(), &end, 10));
      ok = slash != std::string::npos && end == k_n.c_str() + slash;
      if (ok) {
        suite.shard_count = static_cast<int>(std::strtol(k_n.c_str() + slash + 1, &end, 10));
        ok = *end == '\0' && suite.shard_index >= 1 && suite.shard_index <= suite.shard_count;
      }
      for (const auto& i : m["inputs"]) {
        if (!i.is_string()) ok = false;
        if (ok) suite.inputs.push_back(i.get<std::string>());
      }
      if (ok && m.contains("hashes")) {
        ok = m["hashes"].is_object();
        for (const auto& key : suite.inputs) {
          if (!ok) break;
          ok = m["hashes"].contains(key) && m["hashes"][key].is_string();
          if (ok) suite.hashes.push_back(m["hashes"][key].get<std::string>());
        }
        ok = ok && m["hashes"].size() == suite.inputs.size();
      }
      if (ok && m.contains("split")) {
        ok = m["split"].is_string();
        if (ok) suite.split = m["split"].get<std::string>();
      }
      if (m.contains("selection")) {
        ok = ok && m["selection"].is_string();
        if (ok) suite.selection = m["selection"].get<std::string>();
      }
    }
    if (!ok) {
      out.error =
          "report: \"suite\" is not {\"shard\": \"K/N\", \"inputs\": [...], \"hashes\": {input: "
          "hash}}";
      return out;
    }
    // Absent in reports written before it: complete.
    if (root.contains("incomplete")) {
      if (!root["incomplete"].is_boolean()) {
        out.error = "report: \"incomplete\" is not true or false";
        return out;
      }
      suite.incomplete = root["incomplete"].get<bool>();
    }
    if (suite.incomplete) {
      Reader r;
      const Json* i = r.field(root, "interrupted", "report");
      if (i) {
        suite.interrupted_by = r.str(*i, "signal", "report.interrupted");
        const Json& runs = r.array(*i, "not_flown", "report.interrupted");
        for (std::size_t k = 0; k < runs.size(); ++k) {
          const std::string w = "report.interrupted.not_flown[" + std::to_string(k) + "]";
          SuiteManifest::Run run;
          run.file = r.str(runs[k], "file", w);
          run.variant = r.str(runs[k], "variant", w);
          run.seed = r.count(runs[k], "seed", w);
          suite.not_flown.push_back(std::move(run));
        }
      }
      if (!r.error.empty()) {
        out.error = r.error;
        return out;
      }
    }
    out.suite = std::move(suite);
  }
  const Json& scenarios = in.array(root, "scenarios", "report");
  for (std::size_t i = 0; i < scenarios.size() && in.error.empty(); ++i)
    out.runs.push_back(parse_run(scenarios[i], "scenarios[" + std::to_string(i) + "]", in));
  if (!in.error.empty()) {
    out.error = in.error;
    out.runs.clear();
  }
  return out;
}

}  // namespace crazysim::rt::report
