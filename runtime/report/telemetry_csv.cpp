#include "runtime/report/telemetry_csv.h"

#include <fmt/format.h>

#include <cmath>

namespace crazysim::rt::report {

std::string csv_number(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);
  return s;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string traces_csv(const RunResult& run) {
  std::string out = "time_s,drone,x_m,y_m,z_m,ref_x_m,ref_y_m,ref_z_m,tracking_error_m\n";
  auto at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : NAN; };
  for (const auto& d : run.traces) {
    const std::string name = csv_text(d.name);
    for (std::size_t i = 0; i < d.t_s.size(); ++i) {
      out += csv_number(d.t_s[i], 3) + ',' + name;
      for (const auto* v :
           {&d.x_m, &d.y_m, &d.z_m, &d.ref_x_m, &d.ref_y_m, &d.ref_z_m, &d.tracking_error_m})
        out += ',' + csv_number(at(*v, i));
      out += '\n';
    }
  }
  return out;
}

namespace {
// The lower edge (ms) of the bucket holding quantile q; "" without packets.
std::string bucket_quantile(const std::vector<std::uint64_t>& h, double q) {
  std::uint64_t total = 0;
  for (auto c : h) total += c;
  if (total == 0) return "";
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    seen += h[i];
    if (static_cast<double>(seen) >= q * static_cast<double>(total)) return std::to_string(i);
  }
  return std::to_string(h.size() - 1);
}
}  // namespace

std::string radio_csv(const RunResult& run) {
  std::string out =
      "drone,radio,direction,sent,delivered,retried,lost,latency_p50_ms,latency_p99_ms,"
      "latency_max_ms\n";
  for (const auto& s : run.radio) {
    for (const auto& [dir, l] :
         {std::pair<const char*, const LinkStats&>{"uplink", s.uplink}, {"downlink", s.downlink}}) {
      out +=
          fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_text(s.drone), s.radio, dir, l.sent,
                      l.delivered, l.retried, l.lost, bucket_quantile(l.latency_histogram_ms, 0.5),
                      bucket_quantile(l.latency_histogram_ms, 0.99),
                      bucket_quantile(l.latency_histogram_ms, 1.0));
    }
  }
  return out;
}

}  // namespace crazysim::rt::report
