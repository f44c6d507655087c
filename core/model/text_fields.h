// Splitting text lines into numbers for the model and metric text formats (TUM, KITTI,
// relations), and the shortest decimal text of a double.
#pragma once

#include <string>
#include <vector>

namespace agrimap {

// Removes a '#' comment (when `comments`), splits on spaces, tabs and commas and parses each
// field as a finite double (locale-independent). On failure returns false and the offending
// field in `bad`.
bool parse_number_fields(const std::string& line, std::vector<double>* out, std::string* bad,
                         bool comments = true);

// Shortest decimal text that reads back to the same double.
std::string format_number(double value);

}  // namespace agrimap
