<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T11:58:43.530713+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="roundabout.nod.xml"/>
        <edge-files value="roundabout.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/riskplan/scenarios/roundabout/roundabout.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-140.00,-140.00,140.00,140.00" origBoundary="-140.00,-140.00,140.00,140.00" projParameter="!"/>

    <edge id=":RE_0" function="internal">
        <lane id=":RE_0_0" index="0" speed="7.28" length="8.68" shape="26.72,1.60 24.65,1.92 22.92,2.88 21.53,4.49 20.48,6.73"/>
    </edge>
    <edge id=":RE_1" function="internal">
        <lane id=":RE_1_0" index="0" speed="7.28" length="8.68" shape="20.48,-6.73 21.53,-4.49 22.92,-2.88 24.65,-1.92 26.72,-1.60"/>
    </edge>
    <edge id=":RE_2" function="internal">
        <lane id=":RE_2_0" index="0" speed="8.33" length="13.72" shape="20.48,-6.73 21.39,-3.30 21.69,0.00 21.39,3.30 20.48,6.73"/>
    </edge>
    <edge id=":RN_0" function="internal">
        <lane id=":RN_0_0" index="0" speed="7.28" length="8.68" shape="-1.60,26.72 -1.92,24.65 -2.88,22.92 -4.49,21.53 -6.73,20.48"/>
    </edge>
    <edge id=":RN_1" function="internal">
        <lane id=":RN_1_0" index="0" speed="7.28" length="8.68" shape="6.73,20.48 4.49,21.53 2.88,22.92 1.92,24.65 1.60,26.72"/>
    </edge>
    <edge id=":RN_2" function="internal">
        <lane id=":RN_2_0" index="0" speed="8.33" length="13.72" shape="6.73,20.48 3.30,21.39 -0.00,21.69 -3.30,21.39 -6.73,20.48"/>
    </edge>
    <edge id=":RS_0" function="internal">
        <lane id=":RS_0_0" index="0" speed="7.28" length="8.68" shape="1.60,-26.72 1.92,-24.65 2.88,-22.92 4.49,-21.53 6.73,-20.48"/>
    </edge>
    <edge id=":RS_1" function="internal">
        <lane id=":RS_1_0" index="0" speed="7.28" length="8.68" shape="-6.73,-20.48 -4.49,-21.53 -2.88,-22.92 -1.92,-24.65 -1.60,-26.72"/>
    </edge>
    <edge id=":RS_2" function="internal">
        <lane id=":RS_2_0" index="0" speed="8.33" length="13.72" shape="-6.73,-20.48 -3.30,-21.39 0.00,-21.69 3.30,-21.39 6.73,-20.48"/>
    </edge>
    <edge id=":RW_0" function="internal">
        <lane id=":RW_0_0" index="0" speed="7.28" length="8.68" shape="-20.48,6.73 -21.53,4.49 -22.92,2.88 -24.65,1.92 -26.72,1.60"/>
    </edge>
    <edge id=":RW_1" function="internal">
        <lane id=":RW_1_0" index="0" speed="8.33" length="13.72" shape="-20.48,6.73 -21.39,3.30 -21.69,-0.00 -21.39,-3.30 -20.48,-6.73"/>
    </edge>
    <edge id=":RW_2" function="internal">
        <lane id=":RW_2_0" index="0" speed="7.28" length="8.68" shape="-26.72,-1.60 -24.65,-1.92 -22.92,-2.88 -21.53,-4.49 -20.48,-6.73"/>
    </edge>

    <edge id="E2RE" from="E" to="RE" priority="1">
        <lane id="E2RE_0" index="0" speed="13.89" length="113.28" shape="140.00,1.60 26.72,1.60"/>
    </edge>
    <edge id="N2RN" from="N" to="RN" priority="1">
        <lane id="N2RN_0" index="0" speed="13.89" length="113.28" shape="-1.60,140.00 -1.60,26.72"/>
    </edge>
    <edge id="RE2E" from="RE" to="E" priority="1">
        <lane id="RE2E_0" index="0" speed="13.89" length="113.28" shape="26.72,-1.60 140.00,-1.60"/>
    </edge>
    <edge id="RE2RN" from="RE" to="RN" priority="2" shape="20.00,0.00 19.83,2.61 19.32,5.18 18.48,7.65 17.32,10.00 15.87,12.18 14.14,14.14 12.18,15.87 10.00,17.32 7.65,18.48 5.18,19.32 2.61,19.83 0.00,20.00">
        <lane id="RE2RN_0" index="0" speed="8.33" length="20.21" shape="20.48,6.73 19.96,8.26 18.71,10.80 17.14,13.16 15.27,15.27 13.16,17.14 10.80,18.71 8.26,19.96 6.73,20.48"/>
    </edge>
    <edge id="RN2N" from="RN" to="N" priority="1">
        <lane id="RN2N_0" index="0" speed="13.89" length="113.28" shape="1.60,26.72 1.60,140.00"/>
    </edge>
    <edge id="RN2RW" from="RN" to="RW" priority="2" shape="0.00,20.00 -2.61,19.83 -5.18,19.32 -7.65,18.48 -10.00,17.32 -12.18,15.87 -14.14,14.14 -15.87,12.18 -17.32,10.00 -18.48,7.65 -19.32,5.18 -19.83,2.61 -20.00,0.00">
        <lane id="RN2RW_0" index="0" speed="8.33" length="20.21" shape="-6.73,20.48 -8.26,19.96 -10.80,18.71 -13.16,17.14 -15.27,15.27 -17.14,13.16 -18.71,10.80 -19.96,8.26 -20.48,6.73"/>
    </edge>
    <edge id="RS2RE" from="RS" to="RE" priority="2" shape="0.00,-20.00 2.61,-19.83 5.18,-19.32 7.65,-18.48 10.00,-17.32 12.18,-15.87 14.14,-14.14 15.87,-12.18 17.32,-10.00 18.48,-7.65 19.32,-5.18 19.83,-2.61 20.00,0.00">
        <lane id="RS2RE_0" index="0" speed="8.33" length="20.21" shape="6.73,-20.48 8.26,-19.96 10.80,-18.71 13.16,-17.14 15.27,-15.27 17.14,-13.16 18.71,-10.80 19.96,-8.26 20.48,-6.73"/>
    </edge>
    <edge id="RS2S" from="RS" to="S" priority="1">
        <lane id="RS2S_0" index="0" speed="13.89" length="113.28" shape="-1.60,-26.72 -1.60,-140.00"/>
    </edge>
    <edge id="RW2RS" from="RW" to="RS" priority="2" shape="-20.00,0.00 -19.83,-2.61 -19.32,-5.18 -18.48,-7.65 -17.32,-10.00 -15.87,-12.18 -14.14,-14.14 -12.18,-15.87 -10.00,-17.32 -7.65,-18.48 -5.18,-19.32 -2.61,-19.83 0.00,-20.00">
        <lane id="RW2RS_0" index="0" speed="8.33" length="20.21" shape="-20.48,-6.73 -19.96,-8.26 -18.71,-10.80 -17.14,-13.16 -15.27,-15.27 -13.16,-17.14 -10.80,-18.71 -8.26,-19.96 -6.73,-20.48"/>
    </edge>
    <edge id="RW2W" from="RW" to="W" priority="1">
        <lane id="RW2W_0" index="0" speed="13.89" length="113.28" shape="-26.72,1.60 -140.00,1.60"/>
    </edge>
    <edge id="S2RS" from="S" to="RS" priority="1">
        <lane id="S2RS_0" index="0" speed="13.89" length="113.28" shape="1.60,-140.00 1.60,-26.72"/>
    </edge>
    <edge id="W2RW" from="W" to="RW" priority="1">
        <lane id="W2RW_0" index="0" speed="13.89" length="113.28" shape="-140.00,-1.60 -26.72,-1.60"/>
    </edge>

    <junction id="E" type="dead_end" x="140.00" y="0.00" incLanes="RE2E_0" intLanes="" shape="140.00,0.00 140.00,-3.20 140.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="140.00" incLanes="RN2N_0" intLanes="" shape="0.00,140.00 3.20,140.00 0.00,140.00"/>
    <junction id="RE" type="priority" x="20.00" y="0.00" incLanes="E2RE_0 RS2RE_0" intLanes=":RE_0_0 :RE_1_0 :RE_2_0" shape="26.72,3.20 26.72,-3.20 24.72,-3.61 23.90,-4.11 23.19,-4.82 22.61,-5.73 22.13,-6.85 18.83,-6.61 19.72,-3.89 20.25,-1.79 20.43,-0.00 20.25,1.79 19.72,3.89 18.83,6.61 22.13,6.85 23.19,4.82 23.90,4.11 24.72,3.61 25.67,3.30">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="RN" type="priority" x="0.00" y="20.00" incLanes="N2RN_0 RE2RN_0" intLanes=":RN_0_0 :RN_1_0 :RN_2_0" shape="-3.20,26.72 3.20,26.72 3.61,24.72 4.11,23.90 4.82,23.19 5.73,22.61 6.85,22.13 6.61,18.83 3.89,19.72 1.79,20.25 0.00,20.43 -1.79,20.25 -3.89,19.72 -6.61,18.83 -6.85,22.13 -4.82,23.19 -4.11,23.90 -3.61,24.72 -3.30,25.67">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="RS" type="priority" x="0.00" y="-20.00" incLanes="S2RS_0 RW2RS_0" intLanes=":RS_0_0 :RS_1_0 :RS_2_0" shape="6.61,-18.83 6.85,-22.13 4.82,-23.19 4.11,-23.90 3.61,-24.72 3.30,-25.67 3.20,-26.72 -3.20,-26.72 -3.61,-24.72 -4.11,-23.90 -4.82,-23.19 -5.73,-22.61 -6.85,-22.13 -6.61,-18.83 -3.89,-19.72 -1.79,-20.25 -0.00,-20.43 1.79,-20.25 3.89,-19.72">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="RW" type="priority" x="-20.00" y="0.00" incLanes="RN2RW_0 W2RW_0" intLanes=":RW_0_0 :RW_1_0 :RW_2_0" shape="-22.13,6.85 -18.83,6.61 -19.72,3.89 -20.25,1.79 -20.43,0.00 -20.25,-1.79 -19.72,-3.89 -18.83,-6.61 -22.13,-6.85 -23.19,-4.82 -23.90,-4.11 -24.72,-3.61 -25.67,-3.30 -26.72,-3.20 -26.72,3.20 -24.72,3.61 -23.90,4.11 -23.19,4.82 -22.61,5.73">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="010" foes="010" cont="0"/>
    </junction>
    <junction id="S" type="dead_end" x="0.00" y="-140.00" incLanes="RS2S_0" intLanes="" shape="0.00,-140.00 -3.20,-140.00 0.00,-140.00"/>
    <junction id="W" type="dead_end" x="-140.00" y="0.00" incLanes="RW2W_0" intLanes="" shape="-140.00,0.00 -140.00,3.20 -140.00,0.00"/>

    <connection from="E2RE" to="RE2RN" fromLane="0" toLane="0" via=":RE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N2RN" to="RN2RW" fromLane="0" toLane="0" via=":RN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="RE2RN" to="RN2N" fromLane="0" toLane="0" via=":RN_1_0" dir="r" state="M"/>
    <connection from="RE2RN" to="RN2RW" fromLane="0" toLane="0" via=":RN_2_0" dir="s" state="M"/>
    <connection from="RN2RW" to="RW2W" fromLane="0" toLane="0" via=":RW_0_0" dir="r" state="M"/>
    <connection from="RN2RW" to="RW2RS" fromLane="0" toLane="0" via=":RW_1_0" dir="s" state="M"/>
    <connection from="RS2RE" to="RE2E" fromLane="0" toLane="0" via=":RE_1_0" dir="r" state="M"/>
    <connection from="RS2RE" to="RE2RN" fromLane="0" toLane="0" via=":RE_2_0" dir="s" state="M"/>
    <connection from="RW2RS" to="RS2S" fromLane="0" toLane="0" via=":RS_1_0" dir="r" state="M"/>
    <connection from="RW2RS" to="RS2RE" fromLane="0" toLane="0" via=":RS_2_0" dir="s" state="M"/>
    <connection from="S2RS" to="RS2RE" fromLane="0" toLane="0" via=":RS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W2RW" to="RW2RS" fromLane="0" toLane="0" via=":RW_2_0" dir="r" state="m" visibility="9.00"/>

    <connection from=":RE_0" to="RE2RN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RE_1" to="RE2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RE_2" to="RE2RN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RN_0" to="RN2RW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RN_1" to="RN2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RN_2" to="RN2RW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RS_0" to="RS2RE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RS_1" to="RS2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RS_2" to="RS2RE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_0" to="RW2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":RW_1" to="RW2RS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_2" to="RW2RS" fromLane="0" toLane="0" dir="r" state="M"/>

    <roundabout nodes="RE RN RS RW" edges="RE2RN RN2RW RS2RE RW2RS"/>

</net>
