#include "model/text_fields.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace agrimap {
namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; }

}  // namespace

bool parse_number_fields(const std::string& line, std::vector<double>* out, std::string* bad,
                         bool comments) {
  out->clear();
  const std::size_t end = comments ? std::min(line.find('#'), line.size()) : line.size();
  std::size_t i = 0;
  while (i < end) {
    while (i < end && is_separator(line[i])) ++i;
    if (i >= end) break;
    std::size_t j = i;
    while (j < end && !is_separator(line[j])) ++j;
    const char* first = line.data() + i;
    const char* last = line.data() + j;
    if (*first == '+') ++first;  // from_chars rejects a leading '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || !std::isfinite(value)) {
      *bad = line.substr(i, j - i);
      return false;
    }
    out->push_back(value);
    i = j;
  }
  return true;
}

std::string format_number(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

}  // namespace agrimap
