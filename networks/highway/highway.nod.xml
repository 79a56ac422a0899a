<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1.2 km motorway, three lanes each way on two carriageways 6 m apart, with an on-ramp
     joining eastbound at x = 500 through a 200 m acceleration lane. Metres, y grows north. -->
<nodes>
    <node id="east_start" x="0" y="100" type="priority"/>
    <node id="merge" x="500" y="100" type="priority"/>
    <node id="merge_end" x="700" y="100" type="priority"/>
    <node id="east_end" x="1200" y="100" type="priority"/>
    <node id="ramp_start" x="200" y="40" type="priority"/>
    <node id="west_start" x="1200" y="106" type="priority"/>
    <node id="west_end" x="0" y="106" type="priority"/>
</nodes>
