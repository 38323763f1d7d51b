<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's roundabout case: the ego comes from the south arm and goes straight through
     (exit north); two vehicles already in the ring pass the south entry, where the ego must
     yield, just when a constant-speed ego would enter. The foes drive SUMO's default model;
     their speed factors (speedDev) and Krauss dawdling (sigma) depend on SUMO's seed. -->
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0" color="0,0,1"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="2.5" sigma="0.5" speedDev="0.05" color="1,1,0"/>

  <route id="ego_route" edges="S_in ring_SE ring_EN N_out"/>
  <route id="ring_to_east" edges="ring_NW ring_WS ring_SE E_out"/>

  <vehicle id="foe1" type="car" route="ring_to_east" depart="0" departPos="16" departSpeed="max" departLane="best"/>
  <vehicle id="foe2" type="car" route="ring_to_east" depart="0" departPos="1" departSpeed="max" departLane="best"/>
  <vehicle id="ego" type="ego_car" route="ego_route" depart="0" departPos="40" departSpeed="8" departLane="best"/>
</routes>
