<?xml version="1.0" encoding="UTF-8"?>

<!-- built by networks/build.py with Eclipse SUMO netconvert 1.28.0 from the sources in networks/highway/ -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,40.00,1200.00,106.00" origBoundary="0.00,40.00,1200.00,106.00" projParameter="!"/>

    <edge id=":merge_0" function="internal">
        <lane id=":merge_0_0" index="0" speed="27.78" length="3.00" shape="498.50,92.00 501.50,92.00"/>
        <lane id=":merge_0_1" index="1" speed="27.78" length="3.00" shape="498.50,95.20 501.50,95.20"/>
        <lane id=":merge_0_2" index="2" speed="27.78" length="3.00" shape="498.50,98.40 501.50,98.40"/>
    </edge>
    <edge id=":merge_3" function="internal">
        <lane id=":merge_3_0" index="0" speed="25.00" length="3.00" shape="498.50,88.80 501.50,88.80"/>
    </edge>
    <edge id=":merge_end_0" function="internal">
        <lane id=":merge_end_0_0" index="0" speed="27.78" length="8.00" shape="696.00,92.00 704.00,92.00"/>
        <lane id=":merge_end_0_1" index="1" speed="27.78" length="8.00" shape="696.00,95.20 704.00,95.20"/>
        <lane id=":merge_end_0_2" index="2" speed="27.78" length="8.00" shape="696.00,98.40 704.00,98.40"/>
    </edge>

    <edge id="east_in" from="east_start" to="merge" priority="-1">
        <lane id="east_in_0" index="0" speed="27.78" length="498.50" shape="0.00,92.00 498.50,92.00"/>
        <lane id="east_in_1" index="1" speed="27.78" length="498.50" shape="0.00,95.20 498.50,95.20"/>
        <lane id="east_in_2" index="2" speed="27.78" length="498.50" shape="0.00,98.40 498.50,98.40"/>
    </edge>
    <edge id="east_merge" from="merge" to="merge_end" priority="-1">
        <lane id="east_merge_0" index="0" speed="27.78" length="194.50" acceleration="1" shape="501.50,88.80 696.00,88.80"/>
        <lane id="east_merge_1" index="1" speed="27.78" length="194.50" shape="501.50,92.00 696.00,92.00"/>
        <lane id="east_merge_2" index="2" speed="27.78" length="194.50" shape="501.50,95.20 696.00,95.20"/>
        <lane id="east_merge_3" index="3" speed="27.78" length="194.50" shape="501.50,98.40 696.00,98.40"/>
    </edge>
    <edge id="east_out" from="merge_end" to="east_end" priority="-1">
        <lane id="east_out_0" index="0" speed="27.78" length="496.00" shape="704.00,92.00 1200.00,92.00"/>
        <lane id="east_out_1" index="1" speed="27.78" length="496.00" shape="704.00,95.20 1200.00,95.20"/>
        <lane id="east_out_2" index="2" speed="27.78" length="496.00" shape="704.00,98.40 1200.00,98.40"/>
    </edge>
    <edge id="ramp" from="ramp_start" to="merge" priority="-1" shape="200.00,40.00 300.00,58.00 400.00,80.00 450.00,88.00 480.00,90.40 500.00,90.40">
        <lane id="ramp_0" index="0" speed="22.22" length="302.95" shape="200.28,38.43 300.31,56.43 400.30,78.43 450.19,86.41 480.06,88.80 498.50,88.80"/>
    </edge>
    <edge id="west" from="west_start" to="west_end" priority="-1">
        <lane id="west_0" index="0" speed="27.78" length="1200.00" shape="1200.00,114.00 0.00,114.00"/>
        <lane id="west_1" index="1" speed="27.78" length="1200.00" shape="1200.00,110.80 0.00,110.80"/>
        <lane id="west_2" index="2" speed="27.78" length="1200.00" shape="1200.00,107.60 0.00,107.60"/>
    </edge>

    <junction id="east_end" type="dead_end" x="1200.00" y="100.00" incLanes="east_out_0 east_out_1 east_out_2" intLanes="" shape="1200.00,90.40 1200.00,100.00"/>
    <junction id="east_start" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,90.40"/>
    <junction id="merge" type="priority" x="500.00" y="100.00" incLanes="east_in_0 east_in_1 east_in_2 ramp_0" intLanes=":merge_0_0 :merge_0_1 :merge_0_2 :merge_3_0" shape="501.50,100.00 501.50,87.20 498.50,87.20 498.50,100.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="merge_end" type="priority" x="700.00" y="100.00" incLanes="east_merge_0 east_merge_1 east_merge_2 east_merge_3" intLanes=":merge_end_0_0 :merge_end_0_1 :merge_end_0_2" shape="704.00,100.00 704.00,90.40 700.97,89.57 699.03,88.03 697.79,87.44 696.00,87.20 696.00,100.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="200.00" y="40.00" incLanes="" intLanes="" shape="200.00,40.00 200.57,36.85"/>
    <junction id="west_end" type="dead_end" x="0.00" y="106.00" incLanes="west_0 west_1 west_2" intLanes="" shape="0.00,115.60 0.00,106.00"/>
    <junction id="west_start" type="dead_end" x="1200.00" y="106.00" incLanes="" intLanes="" shape="1200.00,106.00 1200.00,115.60"/>

    <connection from="east_in" to="east_merge" fromLane="0" toLane="1" via=":merge_0_0" dir="s" state="M"/>
    <connection from="east_in" to="east_merge" fromLane="1" toLane="2" via=":merge_0_1" dir="s" state="M"/>
    <connection from="east_in" to="east_merge" fromLane="2" toLane="3" via=":merge_0_2" dir="s" state="M"/>
    <connection from="east_merge" to="east_out" fromLane="1" toLane="0" via=":merge_end_0_0" dir="s" state="M"/>
    <connection from="east_merge" to="east_out" fromLane="2" toLane="1" via=":merge_end_0_1" dir="s" state="M"/>
    <connection from="east_merge" to="east_out" fromLane="3" toLane="2" via=":merge_end_0_2" dir="s" state="M"/>
    <connection from="ramp" to="east_merge" fromLane="0" toLane="0" via=":merge_3_0" dir="s" state="M"/>

    <connection from=":merge_0" to="east_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":merge_0" to="east_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":merge_0" to="east_merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":merge_3" to="east_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="east_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":merge_end_0" to="east_out" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
