<?xml version="1.0" encoding="UTF-8"?>
<!-- T-junction: the east-west main road has priority, the minor road joins from the south (the ego's road). -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-60.0" type="dead_end"/>
    <node id="E" x="120.0" y="0.0" type="dead_end"/>
    <node id="W" x="-200.0" y="0.0" type="dead_end"/>
</nodes>
