<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="east_in" from="east_end" to="centre" numLanes="2" speed="13.89"/>
    <edge id="east_out" from="centre" to="east_end" numLanes="2" speed="13.89"/>
    <edge id="north_in" from="north_end" to="centre" numLanes="2" speed="13.89"/>
    <edge id="north_out" from="centre" to="north_end" numLanes="2" speed="13.89"/>
    <edge id="west_in" from="west_end" to="centre" numLanes="2" speed="13.89"/>
    <edge id="west_out" from="centre" to="west_end" numLanes="2" speed="13.89"/>
    <edge id="south_in" from="south_end" to="centre" numLanes="2" speed="13.89"/>
    <edge id="south_out" from="centre" to="south_end" numLanes="2" speed="13.89"/>
</edges>
