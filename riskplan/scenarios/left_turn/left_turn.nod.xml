<?xml version="1.0" encoding="UTF-8"?>
<!-- 4-way junction without traffic lights: north-south is the priority road: the ego comes from the south, the oncoming lane has priority over its left turn. -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="priority"/>
    <node id="S" x="0.0" y="-80.0" type="dead_end"/>
    <node id="N" x="0.0" y="80.0" type="dead_end"/>
    <node id="E" x="80.0" y="0.0" type="dead_end"/>
    <node id="W" x="-80.0" y="0.0" type="dead_end"/>
</nodes>
