<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's information-gathering case: the ego comes up the minor road (south) and turns
     right (east), yielding to traffic from the west. foe1 approaches from the west with the
     right of way, arriving when the ego does; on W_in it could still go straight (through the
     ego's merge) or turn right into the minor road; it turns right, away from the ego's path.
     foe1 drives SUMO's default model (comfortable decel 2.5 m/s²); its speed factor (speedDev)
     and Krauss dawdling (sigma) depend on SUMO's seed. -->
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0" color="0,0,1"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="2.5" sigma="0.5" speedDev="0.05" color="1,1,0"/>

  <route id="ego_route" edges="S_in E_out"/>
  <route id="west_to_south" edges="W_in S_out"/>

  <vehicle id="foe1" type="car" route="west_to_south" depart="0" departPos="50" departSpeed="max" departLane="best"/>
  <vehicle id="ego" type="ego_car" route="ego_route" depart="0" departPos="50" departSpeed="8" departLane="best"/>
</routes>
