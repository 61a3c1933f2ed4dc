<?xml version="1.0"?>
<!-- The team's base station (coulomb-robot with its coach option): the coach agent, which knows only what
     its players report, and the team's link to the MSL referee box, whose commands it relays
     to the players. `coulomb export` puts this file in every bundle as coach.xml. The team
     key (a file of 64 hex digits, mode 600) stays outside the bundle; the players' robot
     files name the same key and list this station's address among their intranet peers.
     Format: configs/README.md, "Base-station file". -->
<coulomb-coach format="1">
  <!-- address: the team as the box names it in a command's targetTeam (its multicast group). -->
  <team name="coulomb" address="224.16.32.74"/>
  <cycle period="0.0333333333333333"/>
  <refbox address="127.0.0.1:28098" worldstate_period="0.1"/>
  <input channel="udp-intranet" listen="0.0.0.0:5100" key="/etc/coulomb/team.key"/>
  <output channel="udp-intranet" peers="192.168.1.11:5100,192.168.1.12:5100,192.168.1.13:5100,192.168.1.14:5100,192.168.1.15:5100" key="/etc/coulomb/team.key"/>
</coulomb-coach>
