#include "runtime/report/run_order.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <numeric>

namespace crazysim::rt::report {
namespace {

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Length of the number starting at s[i] (digits, optionally '.' and more digits).
std::size_t number_length(const std::string& s, std::size_t i) {
  std::size_t j = i;
  while (j < s.size() && is_digit(s[j])) ++j;
  if (j + 1 < s.size() && s[j] == '.' && is_digit(s[j + 1])) {
    ++j;
    while (j < s.size() && is_digit(s[j])) ++j;
  }
  return j - i;
}

}  // namespace

int natural_compare(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      std::size_t la = number_length(a, i), lb = number_length(b, j);
      double va = std::strtod(a.substr(i, la).c_str(), nullptr);
      double vb = std::strtod(b.substr(j, lb).c_str(), nullptr);
      if (va != vb) return va < vb ? -1 : 1;
      i += la;
      j += lb;
      continue;
    }
    if (a[i] != b[j])
      return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]) ? -1 : 1;
    ++i;
    ++j;
  }
  if (i < a.size()) return 1;
  if (j < b.size()) return -1;
  return a.compare(b) < 0 ? -1 : (a == b ? 0 : 1);  // "01" vs "1": fall back to bytes
}

bool run_before(const RunResult& a, const RunResult& b) {
  if (a.file != b.file) return a.file < b.file;
  int c = natural_compare(a.variant, b.variant);
  if (c != 0) return c < 0;
  return a.seed < b.seed;
}

void sort_runs(std::vector<RunResult>& runs) {
  std::stable_sort(runs.begin(), runs.end(), run_before);
}

std::vector<std::size_t> report_order(const std::vector<RunResult>& runs) {
  std::vector<std::size_t> order(runs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return run_before(runs[x], runs[y]); });
  return order;
}

}  // namespace crazysim::rt::report
