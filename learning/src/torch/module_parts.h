#pragma once
// The module's pieces, joined into its Api in module_entry.cpp.
#include "torch_module.h"

namespace coulomb::torch_module {

FieldGradient field_loss_torch(const FieldRows& rows);
std::unique_ptr<CriticNet> make_critic_torch(int inputs, int hidden, std::uint64_t seed);

}  // namespace coulomb::torch_module
