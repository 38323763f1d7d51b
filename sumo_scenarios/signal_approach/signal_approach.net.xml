<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 17:34:49 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="signal_approach.nod.xml"/>
        <edge-files value="signal_approach.edg.xml"/>
        <tllogic-files value="signal_approach.tll.xml"/>
    </input>

    <output>
        <output-file value="signal_approach.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-150.00,-420.00,150.00,0.00" origBoundary="-150.00,-420.00,150.00,0.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="11.20" shape="7.20,1.60 -4.00,1.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="6.51" length="9.03" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="7.33" length="11.73" shape="1.60,-7.20 1.25,-3.35 0.20,-0.60 -1.55,1.05 -4.00,1.60"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="13.89" length="11.20" shape="-4.00,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":L_0" function="internal">
        <lane id=":L_0_0" index="0" speed="13.89" length="0.10" shape="1.60,-220.00 1.60,-220.00"/>
    </edge>

    <edge id="E_in" from="aE" to="C" priority="2">
        <lane id="E_in_0" index="0" speed="13.89" length="142.80" shape="150.00,1.60 7.20,1.60"/>
    </edge>
    <edge id="E_out" from="C" to="aE" priority="2">
        <lane id="E_out_0" index="0" speed="13.89" length="142.80" shape="7.20,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="S_far" from="aS" to="L" priority="1">
        <lane id="S_far_0" index="0" speed="13.89" length="200.00" shape="1.60,-420.00 1.60,-220.00"/>
    </edge>
    <edge id="S_in" from="L" to="C" priority="1">
        <lane id="S_in_0" index="0" speed="13.89" length="212.80" shape="1.60,-220.00 1.60,-7.20"/>
    </edge>
    <edge id="W_in" from="aW" to="C" priority="2">
        <lane id="W_in_0" index="0" speed="13.89" length="146.00" shape="-150.00,-1.60 -4.00,-1.60"/>
    </edge>
    <edge id="W_out" from="C" to="aW" priority="2">
        <lane id="W_out_0" index="0" speed="13.89" length="146.00" shape="-4.00,1.60 -150.00,1.60"/>
    </edge>

    <tlLogic id="L" type="static" programID="0" offset="0">
        <phase duration="40" state="r"/>
        <phase duration="60" state="G"/>
    </tlLogic>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="E_in_0 S_in_0 W_in_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0" shape="7.20,3.20 7.20,-3.20 4.98,-3.64 4.20,-4.20 3.64,-4.98 3.31,-5.98 3.20,-7.20 0.00,-7.20 -0.44,-4.98 -1.00,-4.20 -1.78,-3.64 -2.78,-3.31 -4.00,-3.20 -4.00,3.20">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="L" type="traffic_light" x="0.00" y="-220.00" incLanes="S_far_0" intLanes=":L_0_0" shape="0.00,-220.00 3.20,-220.00 0.00,-220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="aE" type="dead_end" x="150.00" y="0.00" incLanes="E_out_0" intLanes="" shape="150.00,0.00 150.00,-3.20 150.00,0.00"/>
    <junction id="aS" type="dead_end" x="0.00" y="-420.00" incLanes="" intLanes="" shape="0.00,-420.00 3.20,-420.00"/>
    <junction id="aW" type="dead_end" x="-150.00" y="0.00" incLanes="W_out_0" intLanes="" shape="-150.00,0.00 -150.00,3.20 -150.00,0.00"/>

    <connection from="E_in" to="W_out" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="S_far" to="S_in" fromLane="0" toLane="0" via=":L_0_0" tl="L" linkIndex="0" dir="s" state="O"/>
    <connection from="S_in" to="E_out" fromLane="0" toLane="0" via=":C_1_0" dir="r" state="m"/>
    <connection from="S_in" to="W_out" fromLane="0" toLane="0" via=":C_2_0" dir="l" state="m"/>
    <connection from="W_in" to="E_out" fromLane="0" toLane="0" via=":C_3_0" dir="s" state="M"/>

    <connection from=":C_0" to="W_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="E_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_2" to="W_out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="E_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":L_0" to="S_in" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
