#pragma once
// Typed, checked access to one table of a TOML file. Every key read is
// remembered; finish() rejects keys nobody asked for (typos are errors).
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "scene.hpp"

namespace drycell {

// A number as a loader message shows it: %g, so 1e-12 is not "0.000000".
std::string value_text(double v);

// Reads a TOML file of ours (case, material, study): a missing file, a
// directory, a file above 1 MiB (not one of ours; reading a huge one would
// make `check` slow) or invalid TOML is a CaseError naming the file; `what`
// is the key the message gives for the file itself.
toml::table parse_toml_file(const std::string& path, const std::string& what);

// Top-level keys of a file that must each be one of `known`.
void reject_unknown_keys(const toml::table& t, const std::string& path, const std::set<std::string>& known);

class Section {
 public:
  static constexpr long kIntMax = 2147483647;  // the largest value that fits an int

  Section(const toml::table* t, std::string file, std::string prefix)
      : t_(t), file_(std::move(file)), prefix_(std::move(prefix)) {}

  bool present(const std::string& key) const { return t_ && t_->contains(key); }
  Section sub(const std::string& key, bool required);
  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  double positive(const std::string& key, std::optional<double> fallback = std::nullopt);
  // Integers are range-checked as 64-bit values before anyone narrows them:
  // the message names the allowed range [min, max].
  long integer(const std::string& key, std::optional<long> fallback = std::nullopt, long min = 1,
               long max = kIntMax);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // A text that names a folder or file (a case's run folder, a study's):
  // letters, digits, '_', '-' and '.', not empty, not "." or "..".
  std::string folder_word(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     std::optional<std::string> fallback = std::nullopt);
  // Every element finite (inf and nan are refused, as for number()).
  std::vector<double> numbers(const std::string& key, std::optional<std::vector<double>> fallback = std::nullopt);
  std::vector<long> integers(const std::string& key, std::optional<std::vector<long>> fallback = std::nullopt,
                             long min = 1, long max = kIntMax);
  std::vector<std::string> texts(const std::string& key);
  // A material parameter: a number, or an inline table {value, unit, source}.
  double parameter(const std::string& key);
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  const std::string& file() const { return file_; }
  std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  const toml::node* node(const std::string& key, bool required);
  const toml::table* t_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

}  // namespace drycell
