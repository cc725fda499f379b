<!-- Two-lane main road west to east with an on-ramp from the south-west: the ramp becomes the acceleration lane
     (lane 0) of B2C, which ends at C; the ego must change into the main road's right lane before C. -->
<nodes>
    <node id="A" x="-250.0" y="0.0" type="priority"/>
    <node id="B" x="0.0" y="0.0" type="priority"/>
    <node id="C" x="140.0" y="0.0" type="priority"/>
    <node id="D" x="300.0" y="0.0" type="priority"/>
    <node id="R" x="-160.0" y="-45.0" type="priority"/>
</nodes>
