#pragma once
// A small JSON writer for summary files (non-finite numbers become null).
#include <sstream>
#include <string>
#include <vector>

namespace drycell {

class Json {
 public:
  Json& begin_object(const std::string& key = "");
  Json& end_object();
  Json& begin_array(const std::string& key);
  Json& end_array();
  Json& field(const std::string& key, double v);
  Json& field(const std::string& key, long v);
  Json& field(const std::string& key, int v) { return field(key, static_cast<long>(v)); }
  Json& field(const std::string& key, bool v);
  Json& field(const std::string& key, const std::string& v);
  Json& field(const std::string& key, const char* v) { return field(key, std::string(v)); }
  Json& item(const std::string& v);
  Json& item(double v);
  std::string str() const { return out_.str() + "\n"; }

 private:
  void key(const std::string& k);
  static std::string quote(const std::string& s);
  std::ostringstream out_;
  std::vector<bool> first_{true};
  int depth_ = 0;
};

}  // namespace drycell
