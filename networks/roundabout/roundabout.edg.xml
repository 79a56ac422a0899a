<?xml version="1.0" encoding="UTF-8"?>
<!-- The ring runs counter-clockwise (right-hand traffic) and has priority over the arms. -->
<edges>
    <edge id="ring_east_north" from="ring_east" to="ring_north" numLanes="2" speed="8.33"
          shape="225.00,200.00 224.52,204.88 223.10,209.57 220.79,213.89 217.68,217.68 213.89,220.79 209.57,223.10 204.88,224.52 200.00,225.00"/>
    <edge id="ring_north_west" from="ring_north" to="ring_west" numLanes="2" speed="8.33"
          shape="200.00,225.00 195.12,224.52 190.43,223.10 186.11,220.79 182.32,217.68 179.21,213.89 176.90,209.57 175.48,204.88 175.00,200.00"/>
    <edge id="ring_west_south" from="ring_west" to="ring_south" numLanes="2" speed="8.33"
          shape="175.00,200.00 175.48,195.12 176.90,190.43 179.21,186.11 182.32,182.32 186.11,179.21 190.43,176.90 195.12,175.48 200.00,175.00"/>
    <edge id="ring_south_east" from="ring_south" to="ring_east" numLanes="2" speed="8.33"
          shape="200.00,175.00 204.88,175.48 209.57,176.90 213.89,179.21 217.68,182.32 220.79,186.11 223.10,190.43 224.52,195.12 225.00,200.00"/>
    <edge id="east_in" from="east_end" to="ring_east" numLanes="2" speed="13.89"/>
    <edge id="east_out" from="ring_east" to="east_end" numLanes="2" speed="13.89"/>
    <edge id="north_in" from="north_end" to="ring_north" numLanes="2" speed="13.89"/>
    <edge id="north_out" from="ring_north" to="north_end" numLanes="2" speed="13.89"/>
    <edge id="west_in" from="west_end" to="ring_west" numLanes="2" speed="13.89"/>
    <edge id="west_out" from="ring_west" to="west_end" numLanes="2" speed="13.89"/>
    <edge id="south_in" from="south_end" to="ring_south" numLanes="2" speed="13.89"/>
    <edge id="south_out" from="ring_south" to="south_end" numLanes="2" speed="13.89"/>
    <roundabout nodes="ring_east ring_north ring_west ring_south" edges="ring_east_north ring_north_west ring_west_south ring_south_east"/>
</edges>
