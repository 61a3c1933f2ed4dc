#pragma once
// The LibTorch half of the learners (eq. 2.2's autograd and the critic network) lives in a
// shared module, libcoulomb_torch.so, opened on first use: LibTorch's start-up (about 0.5 s of
// loading and static initialisation) is then paid only by a process that learns with it, not
// by every `coulomb` command and test. What crosses the boundary is plain data and one
// interface; both sides are built together from this header, and `kTorchModuleAbi` (the
// header's SHA-256, learning/CMakeLists.txt) refuses a module built against another layout.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace coulomb::torch_module {

constexpr const char* kTorchModuleAbi = COULOMB_TORCH_MODULE_ABI;

// Eq. 2.2 over θ, flattened: one row per (example, object) term.
struct FieldRows {
  std::vector<double> theta;              // every θ value
  std::int64_t agent_charge_at{0};        // q0's index in theta
  std::vector<std::int64_t> charge_at;    // per term: the charge it reads
  std::vector<std::int64_t> risk_at;      // per term: the move risk of its strategy
  std::vector<std::int64_t> example_of;   // per term: its example
  std::vector<double> scale, cos_a, sin_a;  // per term: bravity / r², and the direction
  std::vector<double> targets;            // per example: x, y (already through u(·) where asked)
  std::vector<double> saturation;         // per example: s (1 where unused)
  std::vector<double> saturated;          // per example: 1 if the error is on u(F), else 0
};

struct FieldGradient {
  double loss{0.0};
  std::vector<double> gradient;  // d loss / d theta[i]
};

// The critic's network (critic.h says what each call does).
class CriticNet {
 public:
  virtual ~CriticNet() = default;
  virtual double value(const std::vector<double>& state) const = 0;
  virtual double td_update(const std::vector<double>& state, double reward, const std::vector<double>& next,
                           bool terminal, double gamma, double lambda, double rate) = 0;
  virtual void reset_traces() = 0;
  virtual std::vector<double> weights() const = 0;
  virtual void set_weights(const std::vector<double>& w) = 0;
};

struct Api {
  const char* abi{nullptr};
  FieldGradient (*field_loss)(const FieldRows& rows){nullptr};
  std::unique_ptr<CriticNet> (*make_critic)(int inputs, int hidden, std::uint64_t seed){nullptr};
};

// The module's one exported symbol.
extern "C" const Api* coulomb_torch_module_api();
constexpr const char* kEntryPoint = "coulomb_torch_module_api";

// Opens the module once per process (thread-safe) and returns its API. std::runtime_error
// naming every place it looked if none holds a module, and at once if the first module found
// does not open or is of another build: a broken installation is never covered up by another.
const Api& api();

// Where api() looks, in order: the installed <prefix>/<libdir>/coulomb/ beside
// <prefix>/bin/coulomb, then the build tree the program was built in.
std::vector<std::string> search_path();

}  // namespace coulomb::torch_module
