#include "app/scene_cache.hpp"

namespace continuum::app {

const render::Scene& SceneCache::update(const core::Document& doc, const SceneOptions& options,
                                        const render::View& /*view*/, const SceneChanges& /*changes*/) {
  scene_ = buildScene(doc, options);
  visibleSegments_ = 0;
  for (const auto& c : scene_.curves) visibleSegments_ += c.bezier.size() / 3;
  return scene_;
}

}  // namespace continuum::app
