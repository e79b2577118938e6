// emit --manifest: the specialized include's record of what it left out, each part with the
// scene field and line that allowed it (docs/scenes.md).
#include <nlohmann/json.hpp>

#include "gen/specialize.h"
#include "gen/version.h"

namespace brdfgen {

std::string manifestJson(const Scene& scene, const SceneInclude& inc, const std::string& output) {
  nlohmann::ordered_json j;
  j["generator"] = "brdfgen " + std::string(kVersion);
  j["scene"] = scene.path;
  j["description"] = describe(scene);
  j["output"] = output.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(output);
  j["variant"] = inc.key.str();
  j["preset"] = scene.presetName.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scene.presetName);
  j["lang"] = std::string(name(inc.lang));
  j["precision"] = std::string(name(inc.precision));
  j["specialized"] = inc.specialized;
  j["exact"] = inc.exact();
  j["entry_point"] = inc.shade.signature;
  auto lights = nlohmann::ordered_json::array();
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const SceneLight& l = scene.lights[i];
    lights.push_back(
        {{"index", i}, {"type", std::string(name(l.type))}, {"count", l.count}, {"fixed", l.fixed}, {"line", l.line}});
  }
  j["lights"] = lights;
  j["templates"] = inc.emitted.templates;
  auto removed = nlohmann::ordered_json::array();
  for (const Removal& r : inc.removed)
    removed.push_back(
        {{"part", r.part}, {"reason", r.reason}, {"field", r.field}, {"line", r.line}, {"exact", r.exact}});
  j["removed"] = removed;
  return j.dump(2) + "\n";
}

}  // namespace brdfgen
