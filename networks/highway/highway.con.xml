<?xml version="1.0" encoding="UTF-8"?>
<!-- The ramp becomes the acceleration lane (lane 0), which ends by merging left. -->
<connections>
    <connection from="ramp" to="east_merge" fromLane="0" toLane="0"/>
    <connection from="east_in" to="east_merge" fromLane="0" toLane="1"/>
    <connection from="east_in" to="east_merge" fromLane="1" toLane="2"/>
    <connection from="east_in" to="east_merge" fromLane="2" toLane="3"/>
    <connection from="east_merge" to="east_out" fromLane="1" toLane="0"/>
    <connection from="east_merge" to="east_out" fromLane="2" toLane="1"/>
    <connection from="east_merge" to="east_out" fromLane="3" toLane="2"/>
</connections>
