<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:03:04.236377+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="on_ramp.nod.xml"/>
        <edge-files value="on_ramp.edg.xml"/>
        <connection-files value="on_ramp.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/riskplan/scenarios/on_ramp/on_ramp.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-250.00,-45.00,300.00,0.00" origBoundary="-250.00,-45.00,300.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="16.67" length="3.54" shape="-1.51,-9.64 -0.56,-9.37 -0.01,-8.80 0.54,-8.25 1.49,-8.00"/>
    </edge>
    <edge id=":B_1" function="internal">
        <lane id=":B_1_0" index="0" speed="16.67" length="3.00" shape="-1.51,-4.80 1.49,-4.80"/>
        <lane id=":B_1_1" index="1" speed="16.67" length="3.00" shape="-1.51,-1.60 1.49,-1.60"/>
    </edge>
    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="16.67" length="8.00" shape="136.00,-4.80 144.00,-4.80"/>
        <lane id=":C_0_1" index="1" speed="16.67" length="8.00" shape="136.00,-1.60 144.00,-1.60"/>
    </edge>

    <edge id="A2B" from="A" to="B" priority="3">
        <lane id="A2B_0" index="0" speed="16.67" length="248.49" shape="-250.00,-4.80 -1.51,-4.80"/>
        <lane id="A2B_1" index="1" speed="16.67" length="248.49" shape="-250.00,-1.60 -1.51,-1.60"/>
    </edge>
    <edge id="B2C" from="B" to="C" priority="3">
        <lane id="B2C_0" index="0" speed="16.67" length="134.51" shape="1.49,-8.00 136.00,-8.00"/>
        <lane id="B2C_1" index="1" speed="16.67" length="134.51" shape="1.49,-4.80 136.00,-4.80"/>
        <lane id="B2C_2" index="2" speed="16.67" length="134.51" shape="1.49,-1.60 136.00,-1.60"/>
    </edge>
    <edge id="C2D" from="C" to="D" priority="3">
        <lane id="C2D_0" index="0" speed="16.67" length="156.00" shape="144.00,-4.80 300.00,-4.80"/>
        <lane id="C2D_1" index="1" speed="16.67" length="156.00" shape="144.00,-1.60 300.00,-1.60"/>
    </edge>
    <edge id="R2B" from="R" to="B" priority="1" shape="-160.00,-45.00 -80.00,-20.00 -35.00,-9.00 0.00,-8.00">
        <lane id="R2B_0" index="0" speed="16.67" length="163.16" shape="-159.52,-46.53 -79.57,-21.54 -34.78,-10.59 -1.51,-9.64"/>
    </edge>

    <junction id="A" type="dead_end" x="-250.00" y="0.00" incLanes="" intLanes="" shape="-250.00,0.00 -250.00,-6.40"/>
    <junction id="B" type="priority" x="0.00" y="0.00" incLanes="R2B_0 A2B_0 A2B_1" intLanes=":B_0_0 :B_1_0 :B_1_1" shape="1.49,0.00 1.49,-9.60 0.33,-10.02 -0.01,-10.40 -0.35,-10.80 -0.81,-11.11 -1.51,-11.24 -1.51,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C" type="priority" x="140.00" y="0.00" incLanes="B2C_0 B2C_1 B2C_2" intLanes=":C_0_0 :C_0_1" shape="144.00,0.00 144.00,-6.40 140.97,-7.23 139.03,-8.77 137.79,-9.36 136.00,-9.60 136.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="D" type="dead_end" x="300.00" y="0.00" incLanes="C2D_0 C2D_1" intLanes="" shape="300.00,-6.40 300.00,0.00"/>
    <junction id="R" type="dead_end" x="-160.00" y="-45.00" incLanes="" intLanes="" shape="-160.00,-45.00 -159.05,-48.05"/>

    <connection from="A2B" to="B2C" fromLane="0" toLane="1" via=":B_1_0" dir="s" state="M"/>
    <connection from="A2B" to="B2C" fromLane="1" toLane="2" via=":B_1_1" dir="s" state="M"/>
    <connection from="B2C" to="C2D" fromLane="1" toLane="0" via=":C_0_0" dir="s" state="M"/>
    <connection from="B2C" to="C2D" fromLane="2" toLane="1" via=":C_0_1" dir="s" state="M"/>
    <connection from="R2B" to="B2C" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="B2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_1" to="B2C" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B_1" to="B2C" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_0" to="C2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_0" to="C2D" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
