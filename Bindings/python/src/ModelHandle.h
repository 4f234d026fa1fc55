#pragma once
/// @file The Python `spacetime.Model`: a model with a workspace of its own (Model.load), or a
/// view of the model and workspace a term sees at one point or at initialize() (valid only
/// during that call).
#include <memory>

#include "Core/Model/Model.h"

namespace spacetime::python {

struct ModelHandle {
  std::shared_ptr<const Model> owned;  ///< set when loaded from Python
  std::shared_ptr<ModelData> ownData;  ///< this handle's workspace, when it has its own
  const Model* model = nullptr;
  ModelData* data = nullptr;

  /// A handle owning a model loaded from a file, with its own workspace.
  static ModelHandle load(const std::string& path);
  /// A view of a model owned elsewhere; with `data` null it makes a workspace of its own.
  static ModelHandle view(const Model& model, ModelData* data);
};

}  // namespace spacetime::python
