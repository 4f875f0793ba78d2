#pragma once
// A check's verdict as a value. Its text ("PASS", "FAIL", "INCONCLUSIVE",
// "NOT APPLICABLE") is what checks.csv and summary.md write; a verdict also
// converts from that text, so a test or a reader can compare with "PASS".
#include <ostream>
#include <string>

namespace drycell::validation {

class Verdict {
 public:
  enum Kind : unsigned char { Pass, Fail, Inconclusive, NotApplicable };
  constexpr Verdict(Kind k = NotApplicable) : kind_(k) {}
  Verdict(const char* text);  // throws std::invalid_argument for any other text
  Verdict(const std::string& text) : Verdict(text.c_str()) {}
  constexpr Kind kind() const { return kind_; }
  const char* text() const;

  friend constexpr bool operator==(Verdict a, Verdict b) { return a.kind_ == b.kind_; }
  friend std::string operator+(Verdict v, const char* s) { return std::string(v.text()) + s; }
  friend std::ostream& operator<<(std::ostream& o, Verdict v) { return o << v.text(); }

 private:
  Kind kind_;
};

// PASS or FAIL for a comparison that applies, else NOT APPLICABLE.
inline Verdict pass_fail(bool applicable, bool pass) {
  return !applicable ? Verdict::NotApplicable : (pass ? Verdict::Pass : Verdict::Fail);
}

}  // namespace drycell::validation
