<?xml version="1.0" encoding="UTF-8"?>
<!-- A signalised crossroads: four arms of 170 m, two lanes each way, 50 km/h, one traffic light
     at the centre (200, 200). Metres, y grows north. -->
<nodes>
    <node id="centre" x="200" y="200" type="traffic_light"/>
    <node id="east_end" x="370" y="200" type="priority"/>
    <node id="north_end" x="200" y="370" type="priority"/>
    <node id="west_end" x="30" y="200" type="priority"/>
    <node id="south_end" x="200" y="30" type="priority"/>
</nodes>
