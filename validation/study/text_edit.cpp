#include "text_edit.hpp"

#include <charconv>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace drycell::study {
namespace {

// [begin, end) of the body of [section]: after its header line, up to the next header.
std::pair<size_t, size_t> section_span(const std::string& text, const std::string& section) {
  const std::regex header("(^|\\n)\\[" + std::regex_replace(section, std::regex("\\."), "\\.") + "\\][^\\n]*\\n");
  std::smatch m;
  if (!std::regex_search(text, m, header)) throw std::runtime_error("no [" + section + "] section");
  const size_t begin = m.position(0) + m.length(0);
  std::smatch next;
  const std::string rest = text.substr(begin);
  const size_t end = std::regex_search(rest, next, std::regex("(^|\\n)\\[")) ? begin + next.position(0) : text.size();
  return {begin, end};
}

}  // namespace

std::string set_key(const std::string& text, const std::string& section, const std::string& key,
                    const std::string& value) {
  const auto [begin, end] = section_span(text, section);
  const std::string body = text.substr(begin, end - begin);
  const std::regex line("(^|\\n)" + key + "[ \\t]*=[^\\n]*");
  std::smatch m;
  if (!std::regex_search(body, m, line)) throw std::runtime_error("no '" + key + " = ...' line in [" + section + "]");
  const std::string old = m.str(0);
  const auto open = std::count(old.begin(), old.end(), '['), close = std::count(old.begin(), old.end(), ']');
  if (open != close) throw std::runtime_error("[" + section + "] " + key + " spans several lines; write it on one");
  std::string out = text;
  out.replace(begin + m.position(0), m.length(0), m.str(1) + key + " = " + value);
  return out;
}

double material_value(const std::string& material_text, const std::string& name) {
  const toml::table t = toml::parse(material_text);
  for (const char* sec : {"parameters", "calibration"}) {
    const toml::node* n = t[sec][name].node();
    if (!n) continue;
    if (auto v = n->value<double>()) return *v;
    if (auto v = t[sec][name]["value"].value<double>()) return *v;
  }
  throw std::runtime_error("material has no parameter or calibration value '" + name + "'");
}

std::string set_material_value(const std::string& material_text, const std::string& name, double value) {
  // name = { value = NUMBER ...   or   name = NUMBER
  const std::regex with_table("(^|\\n)(" + name + "[ \\t]*=[ \\t]*\\{[ \\t]*value[ \\t]*=[ \\t]*)([-+0-9.eE]+)");
  const std::regex plain("(^|\\n)(" + name + "[ \\t]*=[ \\t]*)([-+0-9.eE]+)");
  std::smatch m;
  if (!std::regex_search(material_text, m, with_table) && !std::regex_search(material_text, m, plain))
    throw std::runtime_error("material has no line '" + name + " = ...' to change");
  std::string out = material_text;
  out.replace(m.position(3), m.length(3), toml_number(value));
  if (material_value(out, name) != value) throw std::runtime_error("could not set material value '" + name + "'");
  return out;
}

std::string toml_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string file_tag(double v) {
  std::string s = toml_number(v), out;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  for (char c : s) {
    if (c == '.') out += 'p';
    else if (c == '-') out += 'm';
    else if (c != '+') out += c;
  }
  return out;
}

}  // namespace drycell::study
