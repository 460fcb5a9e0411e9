// Per-thread dynamics buffers for the row expressions (private to sip).
#pragma once

#include <memory>

#include "sipline/dynamics.hpp"

namespace sipline::sip::detail {

template <class S>
struct Workspace {
  explicit Workspace(const Model& model) : dual(model), plain(model) {}
  Data<Dual<S>> dual;
  Data<S> plain;
};

// The calling thread's workspace of scalar type S for `model`, reused across calls (the dynamics
// then allocate nothing). Keyed by the model's address and sizes: a model allocated later at the
// address of a destroyed one never gets buffers of other sizes (Data holds buffers only).
template <class S>
Workspace<S>& threadWorkspace(const Model& model) {
  struct Key {
    const Model* model = nullptr;
    int joints = -1, frames = -1;
    bool operator==(const Key&) const = default;
  };
  thread_local std::unique_ptr<Workspace<S>> ws;
  thread_local Key key;
  const Key k{&model, model.numJoints(), model.numFrames()};
  if (!ws || !(key == k)) {
    ws = std::make_unique<Workspace<S>>(model);
    key = k;
  }
  return *ws;
}

}  // namespace sipline::sip::detail
