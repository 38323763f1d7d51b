<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 12:23:03 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout_random.nod.xml"/>
        <edge-files value="roundabout_random.edg.xml"/>
    </input>

    <output>
        <output-file value="roundabout_random.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-120.00,-120.00,120.00,120.00" origBoundary="-120.00,-120.00,120.00,120.00" projParameter="!"/>

    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" speed="7.09" length="8.45" shape="26.53,1.60 24.45,1.91 22.75,2.84 21.43,4.39 20.48,6.56"/>
    </edge>
    <edge id=":rE_1" function="internal">
        <lane id=":rE_1_0" index="0" speed="7.09" length="8.45" shape="20.48,-6.56 21.43,-4.39 22.75,-2.84 24.45,-1.91 26.53,-1.60"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" speed="8.33" length="13.34" shape="20.48,-6.56 21.30,-3.17 21.57,-0.00 21.30,3.17 20.48,6.56"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" speed="7.09" length="8.45" shape="-1.60,26.53 -1.91,24.45 -2.84,22.75 -4.39,21.43 -6.56,20.48"/>
    </edge>
    <edge id=":rN_1" function="internal">
        <lane id=":rN_1_0" index="0" speed="7.09" length="8.45" shape="6.56,20.48 4.39,21.43 2.84,22.75 1.91,24.45 1.60,26.53"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" speed="8.33" length="13.34" shape="6.56,20.48 3.17,21.30 0.00,21.57 -3.17,21.30 -6.56,20.48"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" speed="7.09" length="8.45" shape="1.60,-26.53 1.91,-24.45 2.84,-22.75 4.39,-21.43 6.56,-20.48"/>
    </edge>
    <edge id=":rS_1" function="internal">
        <lane id=":rS_1_0" index="0" speed="7.09" length="8.45" shape="-6.56,-20.48 -4.39,-21.43 -2.84,-22.75 -1.91,-24.45 -1.60,-26.53"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" speed="8.33" length="13.34" shape="-6.56,-20.48 -3.17,-21.30 -0.00,-21.57 3.17,-21.30 6.56,-20.48"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" speed="7.09" length="8.45" shape="-20.48,6.56 -21.43,4.39 -22.75,2.84 -24.45,1.91 -26.53,1.60"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" speed="8.33" length="13.34" shape="-20.48,6.56 -21.30,3.17 -21.57,0.00 -21.30,-3.17 -20.48,-6.56"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" speed="7.09" length="8.45" shape="-26.53,-1.60 -24.45,-1.91 -22.75,-2.84 -21.43,-4.39 -20.48,-6.56"/>
    </edge>

    <edge id="E_in" from="aE" to="rE" priority="2">
        <lane id="E_in_0" index="0" speed="13.89" length="93.47" shape="120.00,1.60 26.53,1.60"/>
    </edge>
    <edge id="E_out" from="rE" to="aE" priority="2">
        <lane id="E_out_0" index="0" speed="13.89" length="93.47" shape="26.53,-1.60 120.00,-1.60"/>
    </edge>
    <edge id="N_in" from="aN" to="rN" priority="2">
        <lane id="N_in_0" index="0" speed="13.89" length="93.47" shape="-1.60,120.00 -1.60,26.53"/>
    </edge>
    <edge id="N_out" from="rN" to="aN" priority="2">
        <lane id="N_out_0" index="0" speed="13.89" length="93.47" shape="1.60,26.53 1.60,120.00"/>
    </edge>
    <edge id="S_in" from="aS" to="rS" priority="2">
        <lane id="S_in_0" index="0" speed="13.89" length="93.47" shape="1.60,-120.00 1.60,-26.53"/>
    </edge>
    <edge id="S_out" from="rS" to="aS" priority="2">
        <lane id="S_out_0" index="0" speed="13.89" length="93.47" shape="-1.60,-26.53 -1.60,-120.00"/>
    </edge>
    <edge id="W_in" from="aW" to="rW" priority="2">
        <lane id="W_in_0" index="0" speed="13.89" length="93.47" shape="-120.00,-1.60 -26.53,-1.60"/>
    </edge>
    <edge id="W_out" from="rW" to="aW" priority="2">
        <lane id="W_out_0" index="0" speed="13.89" length="93.47" shape="-26.53,1.60 -120.00,1.60"/>
    </edge>
    <edge id="ring_EN" from="rE" to="rN" priority="3" shape="20.00,0.00 19.62,3.90 18.48,7.65 16.63,11.11 14.14,14.14 11.11,16.63 7.65,18.48 3.90,19.62 0.00,20.00">
        <lane id="ring_EN_0" index="0" speed="8.33" length="20.51" shape="20.48,6.56 19.97,8.27 17.97,12.00 15.28,15.28 12.00,17.97 8.27,19.97 6.56,20.48"/>
    </edge>
    <edge id="ring_NW" from="rN" to="rW" priority="3" shape="0.00,20.00 -3.90,19.62 -7.65,18.48 -11.11,16.63 -14.14,14.14 -16.63,11.11 -18.48,7.65 -19.62,3.90 -20.00,0.00">
        <lane id="ring_NW_0" index="0" speed="8.33" length="20.51" shape="-6.56,20.48 -8.27,19.97 -12.00,17.97 -15.28,15.28 -17.97,12.00 -19.97,8.27 -20.48,6.56"/>
    </edge>
    <edge id="ring_SE" from="rS" to="rE" priority="3" shape="0.00,-20.00 3.90,-19.62 7.65,-18.48 11.11,-16.63 14.14,-14.14 16.63,-11.11 18.48,-7.65 19.62,-3.90 20.00,0.00">
        <lane id="ring_SE_0" index="0" speed="8.33" length="20.51" shape="6.56,-20.48 8.27,-19.97 12.00,-17.97 15.28,-15.28 17.97,-12.00 19.97,-8.27 20.48,-6.56"/>
    </edge>
    <edge id="ring_WS" from="rW" to="rS" priority="3" shape="-20.00,0.00 -19.62,-3.90 -18.48,-7.65 -16.63,-11.11 -14.14,-14.14 -11.11,-16.63 -7.65,-18.48 -3.90,-19.62 0.00,-20.00">
        <lane id="ring_WS_0" index="0" speed="8.33" length="20.51" shape="-20.48,-6.56 -19.97,-8.27 -17.97,-12.00 -15.28,-15.28 -12.00,-17.97 -8.27,-19.97 -6.56,-20.48"/>
    </edge>

    <junction id="aE" type="dead_end" x="120.00" y="0.00" incLanes="E_out_0" intLanes="" shape="120.00,0.00 120.00,-3.20 120.00,0.00"/>
    <junction id="aN" type="dead_end" x="0.00" y="120.00" incLanes="N_out_0" intLanes="" shape="0.00,120.00 3.20,120.00 0.00,120.00"/>
    <junction id="aS" type="dead_end" x="0.00" y="-120.00" incLanes="S_out_0" intLanes="" shape="0.00,-120.00 -3.20,-120.00 0.00,-120.00"/>
    <junction id="aW" type="dead_end" x="-120.00" y="0.00" incLanes="W_out_0" intLanes="" shape="-120.00,0.00 -120.00,3.20 -120.00,0.00"/>
    <junction id="rE" type="priority" x="20.00" y="0.00" incLanes="E_in_0 ring_SE_0" intLanes=":rE_0_0 :rE_1_0 :rE_2_0" shape="26.53,3.20 26.53,-3.20 24.55,-3.59 23.75,-4.08 23.07,-4.77 22.53,-5.65 22.11,-6.72 18.86,-6.40 19.64,-3.75 20.10,-1.72 20.26,-0.00 20.10,1.72 19.64,3.75 18.86,6.40 22.11,6.72 23.07,4.77 23.75,4.08 24.55,3.59 25.48,3.30">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="0.00" y="20.00" incLanes="N_in_0 ring_EN_0" intLanes=":rN_0_0 :rN_1_0 :rN_2_0" shape="-3.20,26.53 3.20,26.53 3.59,24.55 4.08,23.75 4.77,23.07 5.65,22.53 6.72,22.11 6.40,18.86 3.75,19.64 1.72,20.10 0.00,20.26 -1.72,20.10 -3.75,19.64 -6.40,18.86 -6.72,22.11 -4.77,23.07 -4.08,23.75 -3.59,24.55 -3.30,25.48">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="0.00" y="-20.00" incLanes="S_in_0 ring_WS_0" intLanes=":rS_0_0 :rS_1_0 :rS_2_0" shape="6.40,-18.86 6.72,-22.11 4.77,-23.07 4.08,-23.75 3.59,-24.55 3.30,-25.48 3.20,-26.53 -3.20,-26.53 -3.59,-24.55 -4.08,-23.75 -4.77,-23.07 -5.65,-22.53 -6.72,-22.11 -6.40,-18.86 -3.75,-19.64 -1.72,-20.10 -0.00,-20.26 1.72,-20.10 3.75,-19.64">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="-20.00" y="0.00" incLanes="ring_NW_0 W_in_0" intLanes=":rW_0_0 :rW_1_0 :rW_2_0" shape="-22.11,6.72 -18.86,6.40 -19.64,3.75 -20.10,1.72 -20.26,0.00 -20.10,-1.72 -19.64,-3.75 -18.86,-6.40 -22.11,-6.72 -23.07,-4.77 -23.75,-4.08 -24.55,-3.59 -25.48,-3.30 -26.53,-3.20 -26.53,3.20 -24.55,3.59 -23.75,4.08 -23.07,4.77 -22.53,5.65">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>

    <connection from="E_in" to="ring_EN" fromLane="0" toLane="0" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N_in" to="ring_NW" fromLane="0" toLane="0" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="S_in" to="ring_SE" fromLane="0" toLane="0" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W_in" to="ring_WS" fromLane="0" toLane="0" via=":rW_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="ring_EN" to="N_out" fromLane="0" toLane="0" via=":rN_1_0" dir="r" state="M"/>
    <connection from="ring_EN" to="ring_NW" fromLane="0" toLane="0" via=":rN_2_0" dir="s" state="M"/>
    <connection from="ring_NW" to="W_out" fromLane="0" toLane="0" via=":rW_0_0" dir="r" state="M"/>
    <connection from="ring_NW" to="ring_WS" fromLane="0" toLane="0" via=":rW_1_0" dir="s" state="M"/>
    <connection from="ring_SE" to="E_out" fromLane="0" toLane="0" via=":rE_1_0" dir="r" state="M"/>
    <connection from="ring_SE" to="ring_EN" fromLane="0" toLane="0" via=":rE_2_0" dir="s" state="M"/>
    <connection from="ring_WS" to="S_out" fromLane="0" toLane="0" via=":rS_1_0" dir="r" state="M"/>
    <connection from="ring_WS" to="ring_SE" fromLane="0" toLane="0" via=":rS_2_0" dir="s" state="M"/>

    <connection from=":rE_0" to="ring_EN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_1" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rE_2" to="ring_EN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_0" to="ring_NW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_1" to="N_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rN_2" to="ring_NW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_0" to="ring_SE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_1" to="S_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rS_2" to="ring_SE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_0" to="W_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rW_1" to="ring_WS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_2" to="ring_WS" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="rE rN rS rW" edges="ring_EN ring_NW ring_SE ring_WS"/>

</net>
