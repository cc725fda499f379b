<!-- Single-lane roundabout of radius 20 m (ring 30 km/h, counter-clockwise) with four 120 m arms (50 km/h). -->
<nodes>
    <node id="RN" x="0.0" y="20.0" type="priority"/>
    <node id="RW" x="-20.0" y="0.0" type="priority"/>
    <node id="RS" x="0.0" y="-20.0" type="priority"/>
    <node id="RE" x="20.0" y="0.0" type="priority"/>
    <node id="N" x="0.0" y="140.0" type="dead_end"/>
    <node id="W" x="-140.0" y="0.0" type="dead_end"/>
    <node id="S" x="0.0" y="-140.0" type="dead_end"/>
    <node id="E" x="140.0" y="0.0" type="dead_end"/>
</nodes>
