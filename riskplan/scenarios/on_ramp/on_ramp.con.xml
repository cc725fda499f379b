<!-- The ramp feeds the acceleration lane only; the acceleration lane (B2C_0) ends at C. -->
<connections>
    <connection from="R2B" to="B2C" fromLane="0" toLane="0"/>
    <connection from="A2B" to="B2C" fromLane="0" toLane="1"/>
    <connection from="A2B" to="B2C" fromLane="1" toLane="2"/>
    <connection from="B2C" to="C2D" fromLane="1" toLane="0"/>
    <connection from="B2C" to="C2D" fromLane="2" toLane="1"/>
</connections>
