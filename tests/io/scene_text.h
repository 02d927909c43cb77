#pragma once
// Scene text ("s.scad") to the geometry it evaluates to, for the scene tests.

#include <gtest/gtest.h>

#include <string>

#include "coons/csg/evaluate.h"
#include "coons/io/scene_reader.h"
#include "coons/kernel/mesh.h"

namespace coons::io::test {

/// The solid `source` evaluates to, or the error of parsing or evaluating it.
inline Result<kernel::Mesh> Render(const std::string& source) {
  auto scene = ParseScene(source, "s.scad");
  if (!scene.ok()) return std::move(scene).error();
  auto model = csg::Evaluate(scene->root);
  if (!model.ok()) return std::move(model).error();
  return std::move(model->mesh);
}

/// The error of a scene that must fail to parse or to evaluate.
inline Error Failure(const std::string& source) {
  auto m = Render(source);
  EXPECT_FALSE(m.ok()) << source;
  return m.ok() ? Error(ErrorCode::kInternal, "no error") : std::move(m).error();
}

/// The region a 2D scene evaluates to, or the error of parsing or evaluating it.
inline Result<csg::ShapeModel> Shape(const std::string& source) {
  auto scene = ParseScene(source, "s.scad");
  if (!scene.ok()) return std::move(scene).error();
  return csg::EvaluateShape(scene->root);
}

}  // namespace coons::io::test
