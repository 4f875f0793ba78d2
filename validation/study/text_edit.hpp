#pragma once
// Edits of case and material files as text, so that a generated file keeps
// every comment and key of its base and differs only where the study varies it.
#include <string>

namespace drycell::study {

// Replaces the line `key = ...` in [section] (the key must be there, on one line).
// Throws std::runtime_error naming the section and key otherwise.
std::string set_key(const std::string& text, const std::string& section, const std::string& key,
                    const std::string& value);
// A material value: the number of `name` in [parameters] (a number or
// { value = ... }) or [calibration]. Throws std::runtime_error if absent.
double material_value(const std::string& material_text, const std::string& name);
// The material text with that number replaced by `value`.
std::string set_material_value(const std::string& material_text, const std::string& name, double value);
// Shortest text that reads back as exactly v, always a TOML float (1e+05 -> "1e+05", 3 -> "3.0").
std::string toml_number(double v);
// v for file names: 0.15 -> "0p15", 1e-05 -> "1em05", 30000 -> "30000".
std::string file_tag(double v);

}  // namespace drycell::study
