<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T02:04:28.059163+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="merge.nod.xml"/>
        <edge-files value="merge.edg.xml"/>
    </input>

    <output>
        <output-file value="merge.net.xml"/>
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

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-60.00,120.00,0.00" origBoundary="-200.00,-60.00,120.00,0.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="7.50,1.75 -7.50,1.75"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="8.22" length="4.50" width="3.50" shape="7.50,1.75 3.45,1.17 3.10,0.96"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="8.22" length="10.42" width="3.50" shape="3.10,0.96 0.56,-0.56 -1.17,-3.45 -1.75,-7.50"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,-7.50 2.11,-4.98 3.19,-3.19 4.98,-2.11 7.50,-1.75"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="1.75,-7.50 1.17,-3.45 -0.56,-0.56 -3.45,1.17 -7.50,1.75"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-7.50,-1.75 -4.98,-2.11 -3.19,-3.19 -2.11,-4.98 -1.75,-7.50"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-7.50,-1.75 7.50,-1.75"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="2">
        <lane id="C2E_0" index="0" speed="13.89" length="112.50" width="3.50" shape="7.50,-1.75 120.00,-1.75"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="1">
        <lane id="C2S_0" index="0" speed="8.33" length="52.50" width="3.50" shape="-1.75,-7.50 -1.75,-60.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="2">
        <lane id="C2W_0" index="0" speed="13.89" length="192.50" width="3.50" shape="-7.50,1.75 -200.00,1.75"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="2">
        <lane id="E2C_0" index="0" speed="13.89" length="112.50" width="3.50" shape="120.00,1.75 7.50,1.75"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="1">
        <lane id="S2C_0" index="0" speed="8.33" length="52.50" width="3.50" shape="1.75,-60.00 1.75,-7.50"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="2">
        <lane id="W2C_0" index="0" speed="13.89" length="192.50" width="3.50" shape="-200.00,-1.75 -7.50,-1.75"/>
    </edge>

    <junction id="C" type="priority" x="0.00" y="0.00" incLanes="E2C_0 S2C_0 W2C_0" intLanes=":C_0_0 :C_6_0 :C_2_0 :C_3_0 :C_4_0 :C_5_0" shape="7.50,3.50 7.50,-3.50 5.28,-3.94 4.50,-4.50 3.94,-5.28 3.61,-6.28 3.50,-7.50 -3.50,-7.50 -3.94,-5.28 -4.50,-4.50 -5.28,-3.94 -6.28,-3.61 -7.50,-3.50 -7.50,3.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="120.00" y="0.00" incLanes="C2E_0" intLanes="" shape="120.00,0.00 120.00,-3.50 120.00,0.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-60.00" incLanes="C2S_0" intLanes="" shape="0.00,-60.00 -3.50,-60.00 0.00,-60.00"/>
    <junction id="W" type="dead_end" x="-200.00" y="0.00" incLanes="C2W_0" intLanes="" shape="-200.00,0.00 -200.00,3.50 -200.00,0.00"/>

    <junction id=":C_6_0" type="internal" x="3.10" y="0.96" incLanes=":C_1_0 W2C_0" intLanes=":C_3_0 :C_4_0 :C_5_0"/>

    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="E2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" dir="l" state="m"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_2_0" dir="r" state="m"/>
    <connection from="S2C" to="C2W" fromLane="0" toLane="0" via=":C_3_0" dir="l" state="m"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="M"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_5_0" dir="s" state="M"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" via=":C_6_0" dir="l" state="m"/>
    <connection from=":C_6" to="C2S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_2" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_3" to="C2W" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_4" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
