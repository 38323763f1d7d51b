<?xml version="1.0" encoding="UTF-8"?>
<!-- Ring edges (counter-clockwise, right-hand traffic, 8.33 m/s) drawn as circular arcs, and
     two-way arms (13.89 m/s). Arm edge ids: <arm>_in (towards the ring), <arm>_out. -->
<edges>
  <edge id="ring_EN" from="rE" to="rN" priority="3" numLanes="1" speed="8.33"
        shape="20.00,0.00 19.62,3.90 18.48,7.65 16.63,11.11 14.14,14.14 11.11,16.63 7.65,18.48 3.90,19.62 0.00,20.00"/>
  <edge id="ring_NW" from="rN" to="rW" priority="3" numLanes="1" speed="8.33"
        shape="0.00,20.00 -3.90,19.62 -7.65,18.48 -11.11,16.63 -14.14,14.14 -16.63,11.11 -18.48,7.65 -19.62,3.90 -20.00,0.00"/>
  <edge id="ring_WS" from="rW" to="rS" priority="3" numLanes="1" speed="8.33"
        shape="-20.00,0.00 -19.62,-3.90 -18.48,-7.65 -16.63,-11.11 -14.14,-14.14 -11.11,-16.63 -7.65,-18.48 -3.90,-19.62 0.00,-20.00"/>
  <edge id="ring_SE" from="rS" to="rE" priority="3" numLanes="1" speed="8.33"
        shape="0.00,-20.00 3.90,-19.62 7.65,-18.48 11.11,-16.63 14.14,-14.14 16.63,-11.11 18.48,-7.65 19.62,-3.90 20.00,0.00"/>

  <edge id="E_in" from="aE" to="rE" priority="2" numLanes="1" speed="13.89"/>
  <edge id="E_out" from="rE" to="aE" priority="2" numLanes="1" speed="13.89"/>
  <edge id="N_in" from="aN" to="rN" priority="2" numLanes="1" speed="13.89"/>
  <edge id="N_out" from="rN" to="aN" priority="2" numLanes="1" speed="13.89"/>
  <edge id="W_in" from="aW" to="rW" priority="2" numLanes="1" speed="13.89"/>
  <edge id="W_out" from="rW" to="aW" priority="2" numLanes="1" speed="13.89"/>
  <edge id="S_in" from="aS" to="rS" priority="2" numLanes="1" speed="13.89"/>
  <edge id="S_out" from="rS" to="aS" priority="2" numLanes="1" speed="13.89"/>

  <roundabout nodes="rE rN rW rS" edges="ring_EN ring_NW ring_WS ring_SE"/>
</edges>
