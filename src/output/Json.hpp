#pragma once
// A minimal JSON writer for `--json` (objects, arrays, numbers with 12 significant digits, strings).
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace monotower {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v) { return raw(key, number(v)); }
  JsonObject& add(const std::string& key, int v) { return raw(key, std::to_string(v)); }
  JsonObject& add(const std::string& key, const std::string& v) { return raw(key, quote(v)); }
  JsonObject& add(const std::string& key, const char* v) { return raw(key, quote(v)); }
  JsonObject& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& add(const std::string& key, const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
    return raw(key, s + "]");
  }
  JsonObject& add(const std::string& key, const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return raw(key, s + "]");
  }
  JsonObject& add(const std::string& key, const JsonObject& o) { return raw(key, o.str()); }
  JsonObject& add(const std::string& key, const std::vector<JsonObject>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].str();
    return raw(key, s + "]");
  }
  JsonObject& raw(const std::string& key, const std::string& text) {
    body_ += (body_.empty() ? "" : ", ") + quote(key) + ": " + text;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
  }
  static std::string quote(const std::string& v) {
    std::string s = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\')
        s += '\\', s += c;
      else if (c == '\n')
        s += "\\n";
      else
        s += c;
    }
    return s + "\"";
  }

 private:
  std::string body_;
};

}  // namespace monotower
