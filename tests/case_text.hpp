#pragma once
// Text edits of case files for the case-error, limit and fuzz tests: read a
// library case, change one key, write it beside a copy of its material.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace drycell::test {
namespace fs = std::filesystem;

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A turgor-controlled twin (cases/turgor/<scene>/, its material at
// "../../materials/") as if it lay in cases/<scene>/: the tests write it one
// folder below a copy of materials/.
inline std::string turgor_case_text(const fs::path& p) {
  std::string t = read_text(p);
  const std::string from = "\"../../materials/", to = "\"../materials/";
  const size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << p << " names no ../../materials/ file";
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

inline void write_text(const fs::path& p, const std::string& t) {
  std::ofstream out(p);
  out << t;
}

// Replace the single occurrence of `from` (the edit must hit exactly one place).
inline std::string edit(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the case text";
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// Replace the one line whose key (text before '=', trimmed) is `key`; an
// empty replacement deletes the line.
inline std::string set_line(const std::string& text, const std::string& key, const std::string& replacement) {
  std::istringstream in(text);
  std::string line, out;
  int hits = 0;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    std::string k = eq == std::string::npos ? "" : line.substr(0, eq);
    k.erase(0, k.find_first_not_of(" \t"));
    k.erase(k.find_last_not_of(" \t") + 1);
    if (k == key) {
      ++hits;
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += line + "\n";
    }
  }
  EXPECT_EQ(hits, 1) << "key '" << key << "' found " << hits << " times";
  return out;
}


}  // namespace drycell::test
