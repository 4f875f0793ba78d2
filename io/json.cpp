#include "json.hpp"

#include <cmath>
#include <iomanip>

namespace drycell {

std::string Json::quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

void Json::key(const std::string& k) {
  if (!first_.back()) out_ << ",";
  first_.back() = false;
  out_ << "\n" << std::string(2 * depth_, ' ');
  if (!k.empty()) out_ << quote(k) << ": ";
}

Json& Json::begin_object(const std::string& k) {
  if (depth_ > 0 || !k.empty()) key(k);
  out_ << "{";
  first_.push_back(true);
  ++depth_;
  return *this;
}
Json& Json::end_object() {
  first_.pop_back();
  --depth_;
  out_ << "\n" << std::string(2 * depth_, ' ') << "}";
  return *this;
}
Json& Json::begin_array(const std::string& k) {
  key(k);
  out_ << "[";
  first_.push_back(true);
  ++depth_;
  return *this;
}
Json& Json::end_array() {
  first_.pop_back();
  --depth_;
  out_ << "\n" << std::string(2 * depth_, ' ') << "]";
  return *this;
}
Json& Json::field(const std::string& k, double v) {
  key(k);
  if (std::isfinite(v)) out_ << std::setprecision(10) << v; else out_ << "null";
  return *this;
}
Json& Json::field(const std::string& k, long v) { key(k); out_ << v; return *this; }
Json& Json::field(const std::string& k, bool v) { key(k); out_ << (v ? "true" : "false"); return *this; }
Json& Json::field(const std::string& k, const std::string& v) { key(k); out_ << quote(v); return *this; }
Json& Json::item(const std::string& v) { key(""); out_ << quote(v); return *this; }
Json& Json::item(double v) {
  key("");
  if (std::isfinite(v)) out_ << std::setprecision(10) << v; else out_ << "null";
  return *this;
}

}  // namespace drycell
