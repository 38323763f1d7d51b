<?xml version="1.0" encoding="UTF-8"?>
<!-- The ego departs 420 m upstream of C; SUMO's driver stops it at the red light L (red until
     40 s), then drives it on; crossplan takes over within run.handover_m of C and turns right
     (east) into the major road, yielding to the cars from the west (every 8 s from 40 s).
     "parked" stands 410 m upstream of C for the whole run, outside the tracking range: it must
     not appear in trajectory.csv. -->
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0" color="0,0,1"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.05" color="1,1,0"/>
  <vehicle id="ego" type="ego_car" depart="0" departPos="0" departSpeed="13.89" departLane="best">
    <route edges="S_far S_in E_out"/>
  </vehicle>
  <vehicle id="parked" type="car" depart="5" departPos="10" departSpeed="0">
    <route edges="S_far S_in E_out"/>
    <stop lane="S_far_0" endPos="15" duration="1000"/>
  </vehicle>
  <flow id="west" type="car" begin="40" end="100" period="8" departPos="0" departSpeed="max" from="W_in" to="E_out"/>
</routes>
