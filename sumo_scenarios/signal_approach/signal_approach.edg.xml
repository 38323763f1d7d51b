<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane roads, 13.89 m/s. The major road (priority 2) has the right of way at C; the
     minor road (priority 1: S_far up to the light, S_in from the light to C) yields. -->
<edges>
  <edge id="W_in" from="aW" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="W_out" from="C" to="aW" priority="2" numLanes="1" speed="13.89"/>
  <edge id="E_in" from="aE" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="E_out" from="C" to="aE" priority="2" numLanes="1" speed="13.89"/>
  <edge id="S_far" from="aS" to="L" priority="1" numLanes="1" speed="13.89"/>
  <edge id="S_in" from="L" to="C" priority="1" numLanes="1" speed="13.89"/>
</edges>
