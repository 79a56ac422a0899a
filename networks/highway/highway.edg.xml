<?xml version="1.0" encoding="UTF-8"?>
<!-- Lanes lie to the right of each edge's line, so eastbound lanes fill y 87-100 and westbound
     lanes y 106-116. Motorway 100 km/h, ramp 80 km/h. -->
<edges>
    <edge id="east_in" from="east_start" to="merge" numLanes="3" speed="27.78"/>
    <edge id="ramp" from="ramp_start" to="merge" numLanes="1" speed="22.22"
          shape="200,40 300,58 400,80 450,88 480,90.4 500,90.4"/>
    <edge id="east_merge" from="merge" to="merge_end" numLanes="4" speed="27.78"/>
    <edge id="east_out" from="merge_end" to="east_end" numLanes="3" speed="27.78"/>
    <edge id="west" from="west_start" to="west_end" numLanes="3" speed="27.78"/>
</edges>
