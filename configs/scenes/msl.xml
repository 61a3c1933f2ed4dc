<?xml version="1.0"?>
<!-- The RoboCup MiddleSize League field of the thesis era (2010) and its robots.
     Lengths in metres, masses in kg, speeds in m/s, angles in degrees, rates per second.
     Format: configs/README.md. -->
<coulomb-scene format="1" name="msl">
  <field length="18" width="12" border="1.0" goal_width="2" goal_height="1" goal_depth="0.6"
         center_circle_radius="2" penalty_area_width="6.5" penalty_area_depth="2.25"
         goal_area_width="3.5" goal_area_depth="0.75" line_width="0.125"/>
  <ball radius="0.11" mass="0.43" rolling_friction="0.008"/>
  <robot radius="0.25" height="0.8" mass="30" wheel_distance="0.2" max_wheel_speed="3.6"
         acceleration="3.5" deceleration="4.0" emergency_deceleration="9"
         top_speed="4" dribble_speed="2.5" max_omega="6" dribble_omega="3"
         kick_max_speed="8" max_lob="50" mouth_depth="0.40" mouth_half_angle="25" handler_max_turn_rate="4"
         handler_steal_distance="0.5" kick_direction_noise="2" kick_speed_noise="0.05"/>
  <physics timestep="0.0020833333333333333" control_steps="16"/>
  <vision range="9" distance_noise="0.02" distance_noise_per_m="0.03" angle_noise="1.0"
          dropout="0.03" false_positive="0.02" occlusion="true"/>
  <odometry slip_noise="0.03"/>
  <intranet latency="0.05" loss="0.02"/>
  <referee half_minutes="10" min_distance="3.0" drop_ball_distance="1.0" carry_limit="3.0" min_setup_seconds="1"
           setup_seconds="5" restart_seconds="7" in_play_distance="0.3" push_speed="1.5" push_distance="0.5"
           area_seconds="1" penalty_distance="3" stalemate_seconds="15"/>
</coulomb-scene>
