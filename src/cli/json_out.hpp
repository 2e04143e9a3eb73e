// Small pieces of hand-written JSON output for the commands that print JSON
// (normals, normals --explain): numbers in shortest round-trip form, strings
// quoted.
#pragma once
#include <string>

namespace pv {

// Appends v in shortest round-trip form; -0 prints as 0, a non-finite value
// as null (JSON has no NaN or Inf).
void put_json_number(std::string& out, double v);

// s as a JSON string: quotes and backslashes escaped, control characters dropped.
std::string json_string(const std::string& s);

}  // namespace pv
