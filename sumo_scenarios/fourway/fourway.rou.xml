<?xml version="1.0" encoding="UTF-8"?>
<!-- Four-way priority junction: the ego crosses the major road from the south (minor road, exit
     north). Crossing traffic: foe1 eastbound and foe2 westbound pass the junction just when a
     constant-speed ego would cross their lanes; foe3 (eastbound) comes much later. Foes drive
     SUMO's default model (comfortable decel 2.5 m/s²); their speed factors (speedDev) and
     Krauss dawdling (sigma) depend on SUMO's seed. -->
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0" color="0,0,1"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="2.5" sigma="0.5" speedDev="0.05" color="1,1,0"/>

  <route id="ego_route" edges="S_in N_out"/>
  <route id="west_to_east" edges="W_in E_out"/>
  <route id="east_to_west" edges="E_in W_out"/>

  <vehicle id="foe1" type="car" route="west_to_east" depart="0" departPos="38" departSpeed="max" departLane="best"/>
  <vehicle id="foe2" type="car" route="east_to_west" depart="0" departPos="26" departSpeed="max" departLane="best"/>
  <vehicle id="ego" type="ego_car" route="ego_route" depart="0" departPos="50" departSpeed="8" departLane="best"/>
  <vehicle id="foe3" type="car" route="west_to_east" depart="14" departPos="0" departSpeed="max" departLane="best"/>
</routes>
