<?xml version="1.0"?>
<!-- One robot of the team with its devices on the same machine: the camera and the encoders
     send to port 5000, the motor and kicker driver listens on port 5001. `coulomb export`
     puts this file in every bundle as robot.xml. To resume after a restart, give the robot a
     checkpoint outside the bundle (a file in the bundle that its manifest does not list makes
     the bundle fail its check), e.g.
       <checkpoint file="/var/lib/coulomb/player2.checkpoint" interval="1"/>
     To report to the base station and the teammates over the team intranet, sealed with the
     team key (a file of 64 hex digits, mode 600, outside the bundle), add e.g.
       <input channel="udp-intranet" listen="0.0.0.0:5100" key="/etc/coulomb/team.key"/>
       <output channel="udp-intranet" peers="192.168.1.10:5100,192.168.1.13:5100" key="/etc/coulomb/team.key"/>
     Format: configs/README.md, "Robot file". -->
<coulomb-robot format="1">
  <player number="2"/>
  <cycle period="0.0333333333333333" watchdog="0.2"/>
  <input channel="udp-devices" listen="127.0.0.1:5000" max_age="0.1"/>
  <output channel="udp-motors" local="127.0.0.1:0" motors="127.0.0.1:5001"/>
</coulomb-robot>
