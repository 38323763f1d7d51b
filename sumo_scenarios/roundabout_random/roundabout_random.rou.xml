<?xml version="1.0" encoding="UTF-8"?>
<!-- Random traffic for batch statistics: from the north, west and east arms to each other exit,
     Bernoulli flows of 0.07 (west arm), 0.05 (north) and 0.03 (east) vehicles/s per exit, about
     1600 vehicles/h in all (SUMO's seed draws the departures, speed factors
     and dawdling). Nobody enters from the south, the ego's arm. The ego departs at 20 s into the
     warmed-up traffic, goes straight through (exit north) and must yield at the south entry to
     the ring traffic from the west arm. -->
<routes>
  <vType id="ego_car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0" speedDev="0" color="0,0,1"/>
  <vType id="car" length="5.0" width="1.8" minGap="2.5" accel="2.6" decel="2.5" sigma="0.5" speedDev="0.1" color="1,1,0"/>

  <route id="ego_route" edges="S_in ring_SE ring_EN N_out"/>
  <route id="E_to_N_route" edges="E_in ring_EN N_out"/>
  <route id="E_to_S_route" edges="E_in ring_EN ring_NW ring_WS S_out"/>
  <route id="E_to_W_route" edges="E_in ring_EN ring_NW W_out"/>
  <route id="N_to_E_route" edges="N_in ring_NW ring_WS ring_SE E_out"/>
  <route id="N_to_S_route" edges="N_in ring_NW ring_WS S_out"/>
  <route id="N_to_W_route" edges="N_in ring_NW W_out"/>
  <route id="W_to_E_route" edges="W_in ring_WS ring_SE E_out"/>
  <route id="W_to_N_route" edges="W_in ring_WS ring_SE ring_EN N_out"/>
  <route id="W_to_S_route" edges="W_in ring_WS S_out"/>

  <flow id="N_to_W" type="car" begin="0" end="100" probability="0.05" departPos="base" departSpeed="max" departLane="best" route="N_to_W_route"/>
  <flow id="N_to_S" type="car" begin="0" end="100" probability="0.05" departPos="base" departSpeed="max" departLane="best" route="N_to_S_route"/>
  <flow id="N_to_E" type="car" begin="0" end="100" probability="0.05" departPos="base" departSpeed="max" departLane="best" route="N_to_E_route"/>
  <flow id="W_to_S" type="car" begin="0" end="100" probability="0.07" departPos="base" departSpeed="max" departLane="best" route="W_to_S_route"/>
  <flow id="W_to_E" type="car" begin="0" end="100" probability="0.07" departPos="base" departSpeed="max" departLane="best" route="W_to_E_route"/>
  <flow id="W_to_N" type="car" begin="0" end="100" probability="0.07" departPos="base" departSpeed="max" departLane="best" route="W_to_N_route"/>
  <flow id="E_to_N" type="car" begin="0" end="100" probability="0.03" departPos="base" departSpeed="max" departLane="best" route="E_to_N_route"/>
  <flow id="E_to_W" type="car" begin="0" end="100" probability="0.03" departPos="base" departSpeed="max" departLane="best" route="E_to_W_route"/>
  <flow id="E_to_S" type="car" begin="0" end="100" probability="0.03" departPos="base" departSpeed="max" departLane="best" route="E_to_S_route"/>

  <vehicle id="ego" type="ego_car" route="ego_route" depart="20" departPos="40" departSpeed="8" departLane="best"/>
</routes>
