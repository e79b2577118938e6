#include "gen/presets.h"

#include "gen/error.h"

namespace brdfgen {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"lecture",
       "ndf=ggx,remap=squared,clamp=lecture,g=schlick-ggx-direct,denom=max-ndotv-ndotl,"
       "ndotv=saturate,fresnel=schlick,f90=one,diffuse=lambert-lecture,split=lecture",
       "the lecture's code, line by line: GGX, Schlick-GGX, Schlick, 4 max(n.v, n.l), Lambert n.l",
       "shared/seed/pbr-direct-light-lecture.md"},
  };
  return list;
}

const Preset& findPreset(std::string_view name) {
  for (const Preset& p : presets())
    if (p.name == name) return p;
  std::string names;
  for (const Preset& p : presets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  throw UserError("unknown preset '" + std::string(name) + "'; presets are: " + names);
}

VariantKey presetKey(std::string_view name) {
  VariantKey key = VariantKey::parse(findPreset(name).key);
  requireValid(key);
  return key;
}

}  // namespace brdfgen
