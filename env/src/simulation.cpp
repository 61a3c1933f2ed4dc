#include "coulomb/env/simulation.h"

#include "coulomb/env/play_frame.h"

#include <cmath>
#include <cstring>
#include <algorithm>
#include <vector>

namespace coulomb {

ModelPtr compile_mjcf(const std::string& xml, const std::string& name) {
  // mjVFS holds fixed arrays for thousands of files: too big for the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = name.empty() ? "scene.xml" : name;
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0)
    throw SimError("cannot create the in-memory MJCF file");
  const int index = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw SimError(std::string("MuJoCo rejected the generated scene: ") + error);
  return ModelPtr(m);
}

Simulation::Simulation(const SceneConfig& scene) : scene_(scene), model_(compile_mjcf(build_mjcf(scene), "scene.xml")) {
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw SimError("MuJoCo could not allocate the simulation data");
  auto id = [&](mjtObj type, const std::string& name) {
    const int i = mj_name2id(model_.get(), type, name.c_str());
    if (i < 0) throw SimError("generated scene lacks " + name);
    return i;
  };
  const int ball_joint = id(mjOBJ_JOINT, "ball_free");
  ball_qpos_ = model_->jnt_qposadr[ball_joint];
  ball_qvel_ = model_->jnt_dofadr[ball_joint];
  ball_geom_ = id(mjOBJ_GEOM, "ball");
  ball_body_ = model_->geom_bodyid[ball_geom_];
  for (int r = 0; r < kRobots; ++r) {
    const std::string n = robot_name(r / kPlayersPerTeam, r % kPlayersPerTeam);
    const int jx = id(mjOBJ_JOINT, n + "_x");
    qpos_[r] = model_->jnt_qposadr[jx];
    qvel_[r] = model_->jnt_dofadr[jx];
    actuator_[r] = id(mjOBJ_ACTUATOR, n + "_vx");
    geom_[r] = id(mjOBJ_GEOM, n);
  }
  mj_forward(model_.get(), data_.get());
}

Simulation::Simulation(const Simulation& other)
    : scene_(other.scene_),
      model_(mj_copyModel(nullptr, other.model_.get())),
      ball_qpos_(other.ball_qpos_),
      ball_qvel_(other.ball_qvel_),
      ball_geom_(other.ball_geom_),
      qpos_(other.qpos_),
      qvel_(other.qvel_),
      actuator_(other.actuator_),
      geom_(other.geom_),
      steps_(other.steps_),
      state_touched_(other.state_touched_),
      last_ctrl_(other.last_ctrl_),
      last_ball_force_(other.last_ball_force_),
      ball_body_(other.ball_body_) {
  if (!model_) throw SimError("MuJoCo could not copy the model");
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw SimError("MuJoCo could not allocate the simulation data");
  mj_copyData(data_.get(), model_.get(), other.data_.get());
}

Pose2 Simulation::robot_pose(int r) const {
  // Slide joints measure displacement from the body's initial position.
  const mjtNum* q = data_->qpos + qpos_[r];
  const int body = model_->geom_bodyid[geom_[r]];
  return {model_->body_pos[3 * body] + q[0], model_->body_pos[3 * body + 1] + q[1], q[2]};
}

Vec2 Simulation::robot_velocity_world(int r) const {
  const mjtNum* v = data_->qvel + qvel_[r];
  return {v[0], v[1]};
}

double Simulation::robot_yaw_rate(int r) const { return data_->qvel[qvel_[r] + 2]; }

void Simulation::set_robot_pose(int r, const Pose2& pose) {
  touched();
  const int body = model_->geom_bodyid[geom_[r]];
  mjtNum* q = data_->qpos + qpos_[r];
  q[0] = pose.x - model_->body_pos[3 * body];
  q[1] = pose.y - model_->body_pos[3 * body + 1];
  q[2] = pose.yaw;
  mjtNum* v = data_->qvel + qvel_[r];
  v[0] = v[1] = v[2] = 0.0;
}

void Simulation::record_step() {
  const auto nu = static_cast<std::size_t>(model_->nu);
  std::vector<double> ctrl(data_->ctrl, data_->ctrl + nu);
  if (ctrl != last_ctrl_) {
    script_->ctrl.push_back(ctrl);
    script_->ctrl_steps.push_back(steps_);
    last_ctrl_ = std::move(ctrl);
  }
  const std::array<double, 2> force{data_->xfrc_applied[6 * ball_body_], data_->xfrc_applied[6 * ball_body_ + 1]};
  if (force != last_ball_force_) {
    script_->ball_force.push_back(force);
    script_->ball_force_steps.push_back(steps_);
    last_ball_force_ = force;
  }
  if (state_touched_) {
    script_->overrides.push_back({steps_, std::vector<double>(data_->qpos, data_->qpos + model_->nq),
                                  std::vector<double>(data_->qvel, data_->qvel + model_->nv)});
    state_touched_ = false;
  }
}

void Simulation::replay(const PhysicsScript& script, long steps) {
  std::size_t next_ctrl = 0, next_override = 0, next_force = 0;
  for (long s = 0; s < steps; ++s) {
    if (next_force < script.ball_force_steps.size() && script.ball_force_steps[next_force] == s) {
      data_->xfrc_applied[6 * ball_body_] = script.ball_force[next_force][0];
      data_->xfrc_applied[6 * ball_body_ + 1] = script.ball_force[next_force][1];
      ++next_force;
    }
    if (next_ctrl < script.ctrl_steps.size() && script.ctrl_steps[next_ctrl] == s) {
      std::copy(script.ctrl[next_ctrl].begin(), script.ctrl[next_ctrl].end(), data_->ctrl);
      ++next_ctrl;
    }
    if (next_override < script.overrides.size() && script.overrides[next_override].step == s) {
      const auto& o = script.overrides[next_override++];
      std::copy(o.qpos.begin(), o.qpos.end(), data_->qpos);
      std::copy(o.qvel.begin(), o.qvel.end(), data_->qvel);
    }
    mj_step(model_.get(), data_.get());
  }
}

void Simulation::command_robot(int r, double vx, double vy, double w) {
  data_->ctrl[actuator_[r]] = vx;
  data_->ctrl[actuator_[r] + 1] = vy;
  data_->ctrl[actuator_[r] + 2] = w;
}

Vec2 Simulation::ball_position() const { return {data_->qpos[ball_qpos_], data_->qpos[ball_qpos_ + 1]}; }
double Simulation::ball_height() const { return data_->qpos[ball_qpos_ + 2]; }
Vec2 Simulation::ball_velocity() const { return {data_->qvel[ball_qvel_], data_->qvel[ball_qvel_ + 1]}; }

void Simulation::set_ball(const Vec2& p, const Vec2& v) {
  touched();
  set_ball_force({0.0, 0.0});
  mjtNum* q = data_->qpos + ball_qpos_;
  q[0] = p.x();
  q[1] = p.y();
  q[2] = scene_.ball.radius;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  mjtNum* dq = data_->qvel + ball_qvel_;
  for (int i = 0; i < 6; ++i) dq[i] = 0.0;
  dq[0] = v.x();
  dq[1] = v.y();
}

double Simulation::ball_vertical_velocity() const { return data_->qvel[ball_qvel_ + 2]; }

void Simulation::set_ball_force(const Vec2& f) {
  data_->xfrc_applied[6 * ball_body_] = f.x();
  data_->xfrc_applied[6 * ball_body_ + 1] = f.y();
}

Vec2 Simulation::ball_force() const { return {data_->xfrc_applied[6 * ball_body_], data_->xfrc_applied[6 * ball_body_ + 1]}; }

void Simulation::kick_ball(const Vec2& v, double vz) {
  touched();
  set_ball_force({0.0, 0.0});
  mjtNum* dq = data_->qvel + ball_qvel_;
  for (int i = 0; i < 6; ++i) dq[i] = 0.0;
  dq[0] = v.x();
  dq[1] = v.y();
  dq[2] = vz;
}

void Simulation::set_ball_velocity(const Vec2& v) {
  touched();
  mjtNum* dq = data_->qvel + ball_qvel_;
  dq[0] = v.x();
  dq[1] = v.y();
  dq[2] = 0.0;
  // Rolling without slipping: spin about the axis perpendicular to travel.
  const double r = scene_.ball.radius;
  dq[3] = -v.y() / r;
  dq[4] = v.x() / r;
  dq[5] = 0.0;
}

int Simulation::robot_touching_ball(int prefer_team) const {
  int chosen = -1;
  double nearest = 1e9;
  bool preferred = false;
  const Vec2 ball = ball_position();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int other = c.geom1 == ball_geom_ ? c.geom2 : (c.geom2 == ball_geom_ ? c.geom1 : -1);
    if (other < 0) continue;
    for (int r = 0; r < kRobots; ++r) {
      if (geom_[r] != other) continue;
      const bool of_team = r / kPlayersPerTeam == prefer_team;
      const Pose2 p = robot_pose(r);
      const double d = (Vec2(p.x, p.y) - ball).norm();
      if ((of_team && !preferred) || (of_team == preferred && d < nearest)) {
        chosen = r;
        nearest = d;
        preferred = of_team;
      }
    }
  }
  return chosen;
}

}  // namespace coulomb

namespace coulomb {

int Simulation::robot_of_geom(int geom) const {
  for (int r = 0; r < kRobots; ++r)
    if (geom_[static_cast<std::size_t>(r)] == geom) return r;
  return -1;
}

std::uint64_t Simulation::robot_contact_pairs() const {
  std::uint64_t pairs = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    int a = robot_of_geom(c.geom1), b = robot_of_geom(c.geom2);
    if (a < 0 || b < 0 || a == b) continue;
    if (a > b) std::swap(a, b);
    pairs |= std::uint64_t{1} << pair_index(a, b);
  }
  return pairs;
}

}  // namespace coulomb
