// `--sea-state` text -> WaveSettings; see SeaStateSpec.hpp.
#include "scenario/SeaStateSpec.hpp"

#include <cmath>
#include <cstdlib>
#include <map>

#include "core/Errors.hpp"

namespace monotower {

WaveSettings parse_sea_state(const std::string& spec, const std::string& source) {
  const auto fail = [&](const std::string& rule) { throw InputError(source, "--sea-state", spec, rule); };
  const std::string form = "write jonswap:hs=H,tp=T[,gamma=G] or pierson-moskowitz:hs=H,tp=T";
  const auto colon = spec.find(':');
  if (colon == std::string::npos) fail(form);
  const std::string kind = spec.substr(0, colon);
  WaveSettings w;
  w.kind = WaveKind::Irregular;
  w.source_file = source;
  if (kind == "jonswap")
    w.spectrum = WaveSpectrumKind::Jonswap;
  else if (kind == "pierson-moskowitz" || kind == "pm")
    w.spectrum = WaveSpectrumKind::PiersonMoskowitz;
  else
    fail("unknown spectrum \"" + kind + "\": " + form);
  std::map<std::string, double> v;
  std::string rest = spec.substr(colon + 1);
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string::npos) fail("\"" + item + "\" is not key=value: " + form);
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(x))
      fail(key + " = \"" + text + "\" is not a finite number");
    if (key != "hs" && key != "tp" && !(key == "gamma" && w.spectrum == WaveSpectrumKind::Jonswap))
      fail("unknown key \"" + key + "\" (hs, tp" +
           std::string(w.spectrum == WaveSpectrumKind::Jonswap ? ", gamma" : "") + ")");
    if (v.count(key)) fail("\"" + key + "\" given twice");
    v[key] = x;
  }
  if (!v.count("hs") || !v.count("tp")) fail("needs hs and tp: " + form);
  w.hs = v["hs"];
  w.tp = v["tp"];
  if (!(w.hs > 0)) fail("hs must be > 0 (significant wave height, m)");
  if (!(w.tp > 0)) fail("tp must be > 0 (peak period, s)");
  if (v.count("gamma")) {
    w.gamma = v["gamma"];
    // DNV-RP-C205 (2010) 3.5.5.5: the JONSWAP form is reasonable for 1 <= gamma <= 7.
    if (!(w.gamma >= 1 && w.gamma <= 7)) fail("gamma must lie in [1, 7] (DNV-RP-C205 3.5.5)");
  }
  return w;
}

}  // namespace monotower
