<?xml version="1.0"?>
<!-- A naive ball chaser: everybody runs at the ball and shoots as soon as it has it. It obeys
     Stop but takes no positions at set pieces. -->
<coulomb-tree format="1" name="chaser">
  <strategic>
    <if test="play != Running"><strategy name="Stopped"/></if>
    <strategy name="Attack"/>
  </strategic>
  <strategy name="Attack">
    <if test="owner == Me"><local name="Shoot"/></if>
    <local name="GotoBall"/>
  </strategy>
  <strategy name="Stopped">
    <local name="Wait"/>
  </strategy>
  <local name="GotoBall"><atomic name="MoveNHandleOn"/></local>
  <local name="Shoot"><atomic name="Kick"/></local>
  <local name="Wait">
    <if test="play == Halted"><atomic name="Stop"/></if>
    <atomic name="Rotate"/>
  </local>
</coulomb-tree>
