#include "toml_section.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace drycell {

std::string value_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void Section::fail(const std::string& key, const std::string& reason) const {
  throw CaseError{file_, path(key), reason};
}

const toml::node* Section::node(const std::string& key, bool required) {
  used_.insert(key);
  const toml::node* n = t_ ? t_->get(key) : nullptr;
  if (!n && required) fail(key, "missing (required)");
  return n;
}

Section Section::sub(const std::string& key, bool required) {
  const toml::node* n = node(key, required);
  if (!n) return Section(nullptr, file_, path(key));
  if (!n->is_table()) fail(key, "must be a table");
  return Section(n->as_table(), file_, path(key));
}

double Section::number(const std::string& key, std::optional<double> fallback) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  std::optional<double> v = n->value<double>();
  if (!n->is_number() || !v) fail(key, "must be a number");
  if (!std::isfinite(*v)) fail(key, "must be finite");
  return *v;
}

double Section::positive(const std::string& key, std::optional<double> fallback) {
  const double v = number(key, fallback);
  if (!(v > 0)) fail(key, "must be positive (got " + value_text(v) + ")");
  return v;
}

namespace {
std::string range_text(long min, long max) {
  char b[64];  // snprintf: GCC 12 warns falsely (-Wrestrict) on "[" + std::to_string(...)
  std::snprintf(b, sizeof b, "[%ld, %ld]", min, max);
  return b;
}
}  // namespace

long Section::integer(const std::string& key, std::optional<long> fallback, long min, long max) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  if (!n->is_integer()) fail(key, "must be an integer in " + range_text(min, max));
  const std::int64_t v = *n->value_exact<std::int64_t>();
  if (v < min || v > max)
    fail(key, "must be an integer in " + range_text(min, max) + " (got " + std::to_string(v) + ")");
  return static_cast<long>(v);
}

bool Section::boolean(const std::string& key, std::optional<bool> fallback) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  if (!n->is_boolean()) fail(key, "must be true or false");
  return *n->value<bool>();
}

std::string Section::text(const std::string& key, std::optional<std::string> fallback) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  if (!n->is_string()) fail(key, "must be a string");
  return *n->value<std::string>();
}

std::string Section::folder_word(const std::string& key) {
  const std::string v = text(key);
  const bool ok = !v.empty() && v != "." && v != ".." &&
                  v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
                      std::string::npos;
  if (!ok)
    fail(key, "must be a word of letters, digits, '_', '-' and '.' (it names a folder; got \"" + v + "\")");
  return v;
}

std::string Section::choice(const std::string& key, const std::vector<std::string>& allowed,
                            std::optional<std::string> fallback) {
  const std::string v = text(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "unknown value '" + v + "' (one of: " + list + ")");
}

std::vector<double> Section::numbers(const std::string& key, std::optional<std::vector<double>> fallback) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  if (!n->is_array()) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_number()) fail(key, "must be an array of numbers");
    const double v = *e.value<double>();
    if (!std::isfinite(v)) fail(key, "must hold finite numbers (got " + value_text(v) + ")");
    out.push_back(v);
  }
  return out;
}

std::vector<long> Section::integers(const std::string& key, std::optional<std::vector<long>> fallback, long min,
                                    long max) {
  const toml::node* n = node(key, !fallback.has_value());
  if (!n) return *fallback;
  const std::string what = "must be an array of integers in " + range_text(min, max);
  if (!n->is_array()) fail(key, what);
  std::vector<long> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_integer()) fail(key, what);
    const std::int64_t v = *e.value_exact<std::int64_t>();
    if (v < min || v > max) fail(key, what + " (got " + std::to_string(v) + ")");
    out.push_back(static_cast<long>(v));
  }
  return out;
}

std::vector<std::string> Section::texts(const std::string& key) {
  const toml::node* n = node(key, true);
  if (!n->is_array()) fail(key, "must be an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_string()) fail(key, "must be an array of strings");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

double Section::parameter(const std::string& key) {
  const toml::node* n = node(key, true);
  if (n->is_number()) return number(key);
  if (!n->is_table()) fail(key, "must be a number or a table {value, unit, source}");
  Section p(n->as_table(), file_, path(key));
  const double v = p.number("value");
  p.text("unit", "");
  p.text("source", "");
  p.text("note", "");
  p.finish();
  return v;
}

void Section::finish() const {
  if (!t_) return;
  for (const auto& [k, v] : *t_)
    if (!used_.count(std::string(k.str()))) throw CaseError{file_, path(std::string(k.str())), "unknown key"};
}

constexpr std::uintmax_t kMaxFileBytes = 1 << 20;

toml::table parse_toml_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw CaseError{path, what, "file not found"};
  if (fs::is_directory(st)) throw CaseError{path, what, "is a directory, not a file"};
  if (!fs::is_regular_file(st)) throw CaseError{path, what, "is not a regular file"};
  if (fs::file_size(path, ec) > kMaxFileBytes) throw CaseError{path, what, "larger than 1 MiB: not a DryCell input file"};
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw CaseError{path, "line " + std::to_string(e.source().begin.line),
                    "not valid TOML: " + std::string(e.description())};
  }
}

void reject_unknown_keys(const toml::table& t, const std::string& path, const std::set<std::string>& known) {
  for (const auto& [k, _] : t)
    if (!known.count(std::string(k.str()))) throw CaseError{path, std::string(k.str()), "unknown key"};
}

}  // namespace drycell
