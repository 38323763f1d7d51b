<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way single-lane roads, 13.89 m/s. The major road (priority 2) has the right of way; the
     minor road (priority 1, the ego's) yields. Edge ids: <arm>_in (towards C), <arm>_out. -->
<edges>
  <edge id="W_in" from="aW" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="W_out" from="C" to="aW" priority="2" numLanes="1" speed="13.89"/>
  <edge id="E_in" from="aE" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="E_out" from="C" to="aE" priority="2" numLanes="1" speed="13.89"/>
  <edge id="S_in" from="aS" to="C" priority="1" numLanes="1" speed="13.89"/>
  <edge id="S_out" from="C" to="aS" priority="1" numLanes="1" speed="13.89"/>
  <edge id="N_in" from="aN" to="C" priority="1" numLanes="1" speed="13.89"/>
  <edge id="N_out" from="C" to="aN" priority="1" numLanes="1" speed="13.89"/>
</edges>
