<edges>
    <edge id="N2RN" from="N" to="RN" numLanes="1" speed="13.89" priority="1"/>
    <edge id="RN2N" from="RN" to="N" numLanes="1" speed="13.89" priority="1"/>
    <edge id="W2RW" from="W" to="RW" numLanes="1" speed="13.89" priority="1"/>
    <edge id="RW2W" from="RW" to="W" numLanes="1" speed="13.89" priority="1"/>
    <edge id="S2RS" from="S" to="RS" numLanes="1" speed="13.89" priority="1"/>
    <edge id="RS2S" from="RS" to="S" numLanes="1" speed="13.89" priority="1"/>
    <edge id="E2RE" from="E" to="RE" numLanes="1" speed="13.89" priority="1"/>
    <edge id="RE2E" from="RE" to="E" numLanes="1" speed="13.89" priority="1"/>
    <edge id="RS2RE" from="RS" to="RE" numLanes="1" speed="8.33" priority="2" shape="-0.00,-20.00 2.61,-19.83 5.18,-19.32 7.65,-18.48 10.00,-17.32 12.18,-15.87 14.14,-14.14 15.87,-12.18 17.32,-10.00 18.48,-7.65 19.32,-5.18 19.83,-2.61 20.00,-0.00"/>
    <edge id="RE2RN" from="RE" to="RN" numLanes="1" speed="8.33" priority="2" shape="20.00,0.00 19.83,2.61 19.32,5.18 18.48,7.65 17.32,10.00 15.87,12.18 14.14,14.14 12.18,15.87 10.00,17.32 7.65,18.48 5.18,19.32 2.61,19.83 0.00,20.00"/>
    <edge id="RN2RW" from="RN" to="RW" numLanes="1" speed="8.33" priority="2" shape="0.00,20.00 -2.61,19.83 -5.18,19.32 -7.65,18.48 -10.00,17.32 -12.18,15.87 -14.14,14.14 -15.87,12.18 -17.32,10.00 -18.48,7.65 -19.32,5.18 -19.83,2.61 -20.00,0.00"/>
    <edge id="RW2RS" from="RW" to="RS" numLanes="1" speed="8.33" priority="2" shape="-20.00,0.00 -19.83,-2.61 -19.32,-5.18 -18.48,-7.65 -17.32,-10.00 -15.87,-12.18 -14.14,-14.14 -12.18,-15.87 -10.00,-17.32 -7.65,-18.48 -5.18,-19.32 -2.61,-19.83 -0.00,-20.00"/>
</edges>
