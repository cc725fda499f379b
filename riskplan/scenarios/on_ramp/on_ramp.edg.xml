<edges>
    <edge id="A2B" from="A" to="B" numLanes="2" speed="16.67" priority="3"/>
    <edge id="B2C" from="B" to="C" numLanes="3" speed="16.67" priority="3"/>
    <edge id="C2D" from="C" to="D" numLanes="2" speed="16.67" priority="3"/>
    <edge id="R2B" from="R" to="B" numLanes="1" speed="16.67" priority="1" shape="-160.0,-45.0 -80.0,-20.0 -35.0,-9.0 0.0,-8.0"/>
</edges>
