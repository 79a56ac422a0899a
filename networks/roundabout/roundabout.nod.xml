<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-lane roundabout (ring radius 25 m) with four arms of 145 m, two lanes each way,
     50 km/h. Centre (200, 200); metres, y grows north. -->
<nodes>
    <node id="ring_east" x="225.00" y="200.00" type="priority"/>
    <node id="ring_north" x="200.00" y="225.00" type="priority"/>
    <node id="ring_west" x="175.00" y="200.00" type="priority"/>
    <node id="ring_south" x="200.00" y="175.00" type="priority"/>
    <node id="east_end" x="370.00" y="200.00" type="priority"/>
    <node id="north_end" x="200.00" y="370.00" type="priority"/>
    <node id="west_end" x="30.00" y="200.00" type="priority"/>
    <node id="south_end" x="200.00" y="30.00" type="priority"/>
</nodes>
