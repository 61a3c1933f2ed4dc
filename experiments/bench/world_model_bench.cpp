// The World Model layer's update per vision frame under each world model (thesis fig. 3.4):
// ARPL against the three absolute localizers, on the synthetic camera's 23-object MSL frame
// run through the real Transfer and Predict layers. `coulomb thesis fig3.4` reports the same
// update on frames recorded in the MuJoCo drill, across landmark-dropout rates.
#include <benchmark/benchmark.h>

#include <vector>

#include "coulomb/gate/synthetic_camera.h"
#include "coulomb/predict/predict_layer.h"
#include "coulomb/protocol/names.h"
#include "coulomb/transfer/transfer_layer.h"
#include "coulomb/world/world_model_layer.h"

namespace coulomb {
namespace {

struct Frame {
  Observation observation;
  Prediction prediction;
};

// Two seconds of synthetic frames at 30 Hz, as the World Model layer receives them.
const std::vector<Frame>& frames() {
  static const std::vector<Frame> recorded = [] {
    std::vector<Frame> out;
    SyntheticCamera camera;
    camera.open();
    TransferLayer transfer{TransferConfig{}};
    PredictLayer predict{PredictConfig{}};
    RawPercepts raw;
    FaultReports faults;
    for (int k = 0; k < 60; ++k) {
      const Stamp now{k * 33333};
      raw = kNoPercepts;
      camera.read(now, raw, faults);
      raw.stamp = now;
      const Observation& obs = transfer.parse(raw, faults);
      out.push_back({obs, predict.update(obs, faults)});
      faults.clear();
    }
    return out;
  }();
  return recorded;
}

void BM_WorldModelUpdate(benchmark::State& state) {
  WorldModelConfig config;
  config.localization.method = static_cast<Localization>(state.range(0));
  WorldModelLayer layer(config, ArplScale(0.26, 20.0), Role::Player, 0, 6);
  const std::vector<Frame>& f = frames();
  std::size_t k = 0;
  for (auto _ : state) {
    const ArplWorld& w = layer.update(f[k].observation, f[k].prediction);
    benchmark::DoNotOptimize(w.objects[0].distance);
    k = (k + 1) % f.size();
  }
  state.SetLabel(to_string(config.localization.method));
}
BENCHMARK(BM_WorldModelUpdate)->DenseRange(0, kLocalizationCount - 1);

}  // namespace
}  // namespace coulomb

BENCHMARK_MAIN();
