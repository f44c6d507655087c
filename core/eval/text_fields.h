// Internal: splitting text lines into numbers for the metric input files (relations).
#pragma once

#include <string>
#include <vector>

namespace agrimap::eval {

// Removes a '#' comment, splits on spaces, tabs and commas and parses each field as a finite
// double (locale-independent). On failure returns false and the offending field in `bad`.
bool parse_number_fields(const std::string& line, std::vector<double>* out, std::string* bad);

// Shortest decimal text that reads back to the same double.
std::string format_number(double value);

}  // namespace agrimap::eval
