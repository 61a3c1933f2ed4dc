#include <torch/torch.h>

#include "torch/module_parts.h"

namespace coulomb::torch_module {

extern "C" __attribute__((visibility("default"))) const Api* coulomb_torch_module_api() {
  // Small tensors: one thread is faster here and keeps every run bit-reproducible.
  static const Api api = [] {
    torch::set_num_threads(1);
    return Api{kTorchModuleAbi, &field_loss_torch, &make_critic_torch};
  }();
  return &api;
}

}  // namespace coulomb::torch_module
