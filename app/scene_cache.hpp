// The canvas's scene kept up to date while the document changes: what a pointer move changed (a range of
// segments, SceneChanges) is rebuilt, the rest is kept.
#pragma once

#include <cstddef>

#include "app/controller.hpp"
#include "app/scene_builder.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

namespace continuum::app {

class SceneCache {
 public:
  /// The scene of `doc` for `options` and `view`, after `changes` (what changed since the last call).
  const render::Scene& update(const core::Document& doc, const SceneOptions& options, const render::View& view,
                              const SceneChanges& changes);
  /// Segments the last update drew (inside the view).
  std::size_t visibleSegments() const { return visibleSegments_; }

 private:
  render::Scene scene_;
  std::size_t visibleSegments_ = 0;
};

}  // namespace continuum::app
