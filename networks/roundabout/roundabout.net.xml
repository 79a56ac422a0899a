<?xml version="1.0" encoding="UTF-8"?>

<!-- built by networks/build.py with Eclipse SUMO netconvert 1.28.0 from the sources in networks/roundabout/ -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="30.00,30.00,370.00,370.00" origBoundary="30.00,30.00,370.00,370.00" projParameter="!"/>

    <edge id=":east_end_0" function="internal">
        <lane id=":east_end_0_0" index="0" speed="3.65" length="4.67" shape="370.00,198.40 371.20,199.20 371.60,200.00 371.20,200.80 370.00,201.60"/>
    </edge>
    <edge id=":north_end_0" function="internal">
        <lane id=":north_end_0_0" index="0" speed="3.65" length="4.67" shape="201.60,370.00 200.80,371.20 200.00,371.60 199.20,371.20 198.40,370.00"/>
    </edge>
    <edge id=":ring_east_0" function="internal">
        <lane id=":ring_east_0_0" index="0" speed="7.15" length="8.63" shape="234.37,204.80 232.17,205.11 230.39,206.03 229.02,207.56 228.07,209.71"/>
        <lane id=":ring_east_0_1" index="1" speed="8.75" length="13.30" shape="234.37,201.60 231.08,202.09 228.39,203.55 226.31,205.98 224.83,209.38"/>
    </edge>
    <edge id=":ring_east_2" function="internal">
        <lane id=":ring_east_2_0" index="0" speed="7.15" length="8.63" shape="228.07,190.29 229.02,192.44 230.39,193.97 232.17,194.89 234.37,195.20"/>
        <lane id=":ring_east_2_1" index="1" speed="7.96" length="10.88" shape="228.07,190.29 229.39,193.84 230.88,196.37 232.54,197.89 234.37,198.40"/>
    </edge>
    <edge id=":ring_east_4" function="internal">
        <lane id=":ring_east_4_0" index="0" speed="8.33" length="19.58" shape="228.07,190.29 229.66,195.94 230.18,200.00 229.66,204.06 228.07,209.71"/>
        <lane id=":ring_east_4_1" index="1" speed="8.33" length="19.58" shape="224.83,190.62 226.36,196.08 226.87,200.00 226.36,203.92 224.83,209.38"/>
    </edge>
    <edge id=":ring_north_0" function="internal">
        <lane id=":ring_north_0_0" index="0" speed="7.15" length="8.63" shape="195.20,234.37 194.89,232.17 193.97,230.39 192.44,229.02 190.29,228.07"/>
        <lane id=":ring_north_0_1" index="1" speed="8.75" length="13.30" shape="198.40,234.37 197.91,231.08 196.45,228.39 194.02,226.31 190.62,224.83"/>
    </edge>
    <edge id=":ring_north_2" function="internal">
        <lane id=":ring_north_2_0" index="0" speed="7.15" length="8.63" shape="209.71,228.07 207.56,229.02 206.03,230.39 205.11,232.17 204.80,234.37"/>
        <lane id=":ring_north_2_1" index="1" speed="7.96" length="10.88" shape="209.71,228.07 206.16,229.39 203.63,230.88 202.11,232.54 201.60,234.37"/>
    </edge>
    <edge id=":ring_north_4" function="internal">
        <lane id=":ring_north_4_0" index="0" speed="8.33" length="19.58" shape="209.71,228.07 204.06,229.66 200.00,230.18 195.94,229.66 190.29,228.07"/>
        <lane id=":ring_north_4_1" index="1" speed="8.33" length="19.58" shape="209.38,224.83 203.92,226.36 200.00,226.87 196.08,226.36 190.62,224.83"/>
    </edge>
    <edge id=":ring_south_0" function="internal">
        <lane id=":ring_south_0_0" index="0" speed="7.15" length="8.63" shape="204.80,165.63 205.11,167.83 206.03,169.61 207.56,170.98 209.71,171.93"/>
        <lane id=":ring_south_0_1" index="1" speed="8.75" length="13.30" shape="201.60,165.63 202.09,168.92 203.55,171.61 205.98,173.69 209.38,175.17"/>
    </edge>
    <edge id=":ring_south_2" function="internal">
        <lane id=":ring_south_2_0" index="0" speed="7.15" length="8.63" shape="190.29,171.93 192.44,170.98 193.97,169.61 194.89,167.83 195.20,165.63"/>
        <lane id=":ring_south_2_1" index="1" speed="7.96" length="10.88" shape="190.29,171.93 193.84,170.61 196.37,169.12 197.89,167.46 198.40,165.63"/>
    </edge>
    <edge id=":ring_south_4" function="internal">
        <lane id=":ring_south_4_0" index="0" speed="8.33" length="19.58" shape="190.29,171.93 195.94,170.34 200.00,169.82 204.06,170.34 209.71,171.93"/>
        <lane id=":ring_south_4_1" index="1" speed="8.33" length="19.58" shape="190.62,175.17 196.08,173.64 200.00,173.13 203.92,173.64 209.38,175.17"/>
    </edge>
    <edge id=":ring_west_0" function="internal">
        <lane id=":ring_west_0_0" index="0" speed="7.15" length="8.63" shape="171.93,209.71 170.98,207.56 169.61,206.03 167.83,205.11 165.63,204.80"/>
        <lane id=":ring_west_0_1" index="1" speed="7.96" length="10.88" shape="171.93,209.71 170.61,206.16 169.12,203.63 167.46,202.11 165.63,201.60"/>
    </edge>
    <edge id=":ring_west_2" function="internal">
        <lane id=":ring_west_2_0" index="0" speed="8.33" length="19.58" shape="171.93,209.71 170.34,204.06 169.82,200.00 170.34,195.94 171.93,190.29"/>
        <lane id=":ring_west_2_1" index="1" speed="8.33" length="19.58" shape="175.17,209.38 173.64,203.92 173.13,200.00 173.64,196.08 175.17,190.62"/>
    </edge>
    <edge id=":ring_west_4" function="internal">
        <lane id=":ring_west_4_0" index="0" speed="7.15" length="8.63" shape="165.63,195.20 167.83,194.89 169.61,193.97 170.98,192.44 171.93,190.29"/>
        <lane id=":ring_west_4_1" index="1" speed="8.75" length="13.30" shape="165.63,198.40 168.92,197.91 171.61,196.45 173.69,194.02 175.17,190.62"/>
    </edge>
    <edge id=":south_end_0" function="internal">
        <lane id=":south_end_0_0" index="0" speed="3.65" length="4.67" shape="198.40,30.00 199.20,28.80 200.00,28.40 200.80,28.80 201.60,30.00"/>
    </edge>
    <edge id=":west_end_0" function="internal">
        <lane id=":west_end_0_0" index="0" speed="3.65" length="4.67" shape="30.00,201.60 28.80,200.80 28.40,200.00 28.80,199.20 30.00,198.40"/>
    </edge>

    <edge id="east_in" from="east_end" to="ring_east" priority="-1">
        <lane id="east_in_0" index="0" speed="13.89" length="135.63" shape="370.00,204.80 234.37,204.80"/>
        <lane id="east_in_1" index="1" speed="13.89" length="135.63" shape="370.00,201.60 234.37,201.60"/>
    </edge>
    <edge id="east_out" from="ring_east" to="east_end" priority="-1">
        <lane id="east_out_0" index="0" speed="13.89" length="135.63" shape="234.37,195.20 370.00,195.20"/>
        <lane id="east_out_1" index="1" speed="13.89" length="135.63" shape="234.37,198.40 370.00,198.40"/>
    </edge>
    <edge id="north_in" from="north_end" to="ring_north" priority="-1">
        <lane id="north_in_0" index="0" speed="13.89" length="135.63" shape="195.20,370.00 195.20,234.37"/>
        <lane id="north_in_1" index="1" speed="13.89" length="135.63" shape="198.40,370.00 198.40,234.37"/>
    </edge>
    <edge id="north_out" from="ring_north" to="north_end" priority="-1">
        <lane id="north_out_0" index="0" speed="13.89" length="135.63" shape="204.80,234.37 204.80,370.00"/>
        <lane id="north_out_1" index="1" speed="13.89" length="135.63" shape="201.60,234.37 201.60,370.00"/>
    </edge>
    <edge id="ring_east_north" from="ring_east" to="ring_north" priority="-1" shape="225.00,200.00 224.52,204.88 223.10,209.57 220.79,213.89 217.68,217.68 213.89,220.79 209.57,223.10 204.88,224.52 200.00,225.00">
        <lane id="ring_east_north_0" index="0" speed="8.33" length="24.75" shape="228.07,209.71 227.56,211.42 224.80,216.57 221.09,221.09 216.57,224.80 211.42,227.56 209.71,228.07"/>
        <lane id="ring_east_north_1" index="1" speed="8.33" length="24.75" shape="224.83,209.38 224.59,210.19 222.13,214.78 218.82,218.82 214.78,222.13 210.19,224.59 209.38,224.83"/>
    </edge>
    <edge id="ring_north_west" from="ring_north" to="ring_west" priority="-1" shape="200.00,225.00 195.12,224.52 190.43,223.10 186.11,220.79 182.32,217.68 179.21,213.89 176.90,209.57 175.48,204.88 175.00,200.00">
        <lane id="ring_north_west_0" index="0" speed="8.33" length="24.75" shape="190.29,228.07 188.58,227.56 183.43,224.80 178.91,221.09 175.20,216.57 172.44,211.42 171.93,209.71"/>
        <lane id="ring_north_west_1" index="1" speed="8.33" length="24.75" shape="190.62,224.83 189.81,224.59 185.22,222.13 181.18,218.82 177.87,214.78 175.41,210.19 175.17,209.38"/>
    </edge>
    <edge id="ring_south_east" from="ring_south" to="ring_east" priority="-1" shape="200.00,175.00 204.88,175.48 209.57,176.90 213.89,179.21 217.68,182.32 220.79,186.11 223.10,190.43 224.52,195.12 225.00,200.00">
        <lane id="ring_south_east_0" index="0" speed="8.33" length="24.75" shape="209.71,171.93 211.42,172.44 216.57,175.20 221.09,178.91 224.80,183.43 227.56,188.58 228.07,190.29"/>
        <lane id="ring_south_east_1" index="1" speed="8.33" length="24.75" shape="209.38,175.17 210.19,175.41 214.78,177.87 218.82,181.18 222.13,185.22 224.59,189.81 224.83,190.62"/>
    </edge>
    <edge id="ring_west_south" from="ring_west" to="ring_south" priority="-1" shape="175.00,200.00 175.48,195.12 176.90,190.43 179.21,186.11 182.32,182.32 186.11,179.21 190.43,176.90 195.12,175.48 200.00,175.00">
        <lane id="ring_west_south_0" index="0" speed="8.33" length="24.75" shape="171.93,190.29 172.44,188.58 175.20,183.43 178.91,178.91 183.43,175.20 188.58,172.44 190.29,171.93"/>
        <lane id="ring_west_south_1" index="1" speed="8.33" length="24.75" shape="175.17,190.62 175.41,189.81 177.87,185.22 181.18,181.18 185.22,177.87 189.81,175.41 190.62,175.17"/>
    </edge>
    <edge id="south_in" from="south_end" to="ring_south" priority="-1">
        <lane id="south_in_0" index="0" speed="13.89" length="135.63" shape="204.80,30.00 204.80,165.63"/>
        <lane id="south_in_1" index="1" speed="13.89" length="135.63" shape="201.60,30.00 201.60,165.63"/>
    </edge>
    <edge id="south_out" from="ring_south" to="south_end" priority="-1">
        <lane id="south_out_0" index="0" speed="13.89" length="135.63" shape="195.20,165.63 195.20,30.00"/>
        <lane id="south_out_1" index="1" speed="13.89" length="135.63" shape="198.40,165.63 198.40,30.00"/>
    </edge>
    <edge id="west_in" from="west_end" to="ring_west" priority="-1">
        <lane id="west_in_0" index="0" speed="13.89" length="135.63" shape="30.00,195.20 165.63,195.20"/>
        <lane id="west_in_1" index="1" speed="13.89" length="135.63" shape="30.00,198.40 165.63,198.40"/>
    </edge>
    <edge id="west_out" from="ring_west" to="west_end" priority="-1">
        <lane id="west_out_0" index="0" speed="13.89" length="135.63" shape="165.63,204.80 30.00,204.80"/>
        <lane id="west_out_1" index="1" speed="13.89" length="135.63" shape="165.63,201.60 30.00,201.60"/>
    </edge>

    <junction id="east_end" type="priority" x="370.00" y="200.00" incLanes="east_out_0 east_out_1" intLanes=":east_end_0_0" shape="370.00,200.00 370.00,193.60 370.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="north_end" type="priority" x="200.00" y="370.00" incLanes="north_out_0 north_out_1" intLanes=":north_end_0_0" shape="200.00,370.00 206.40,370.00 200.00,370.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring_east" type="priority" x="225.00" y="200.00" incLanes="east_in_0 east_in_1 ring_south_east_0 ring_south_east_1" intLanes=":ring_east_0_0 :ring_east_0_1 :ring_east_2_0 :ring_east_2_1 :ring_east_4_0 :ring_east_4_1" shape="234.37,206.40 234.37,193.60 232.24,193.21 231.39,192.73 230.68,192.06 230.12,191.19 229.70,190.13 223.21,190.78 224.32,194.60 224.99,197.52 225.21,200.00 224.99,202.48 224.32,205.40 223.21,209.22 229.70,209.87 230.68,207.94 231.39,207.27 232.24,206.79 233.24,206.50">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="ring_north" type="priority" x="200.00" y="225.00" incLanes="north_in_0 north_in_1 ring_east_north_0 ring_east_north_1" intLanes=":ring_north_0_0 :ring_north_0_1 :ring_north_2_0 :ring_north_2_1 :ring_north_4_0 :ring_north_4_1" shape="193.60,234.37 206.40,234.37 206.79,232.24 207.27,231.39 207.94,230.68 208.81,230.12 209.87,229.70 209.22,223.21 205.40,224.32 202.48,224.99 200.00,225.21 197.52,224.99 194.60,224.32 190.78,223.21 190.13,229.70 192.06,230.68 192.73,231.39 193.21,232.24 193.50,233.24">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="ring_south" type="priority" x="200.00" y="175.00" incLanes="south_in_0 south_in_1 ring_west_south_0 ring_west_south_1" intLanes=":ring_south_0_0 :ring_south_0_1 :ring_south_2_0 :ring_south_2_1 :ring_south_4_0 :ring_south_4_1" shape="209.22,176.79 209.87,170.30 207.94,169.32 207.27,168.61 206.79,167.76 206.50,166.76 206.40,165.63 193.60,165.63 193.21,167.76 192.73,168.61 192.06,169.32 191.19,169.88 190.13,170.30 190.78,176.79 194.60,175.68 197.52,175.01 200.00,174.79 202.48,175.01 205.40,175.68">
        <request index="0" response="010000" foes="010000" cont="0"/>
        <request index="1" response="110000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000010" cont="0"/>
    </junction>
    <junction id="ring_west" type="priority" x="175.00" y="200.00" incLanes="ring_north_west_0 ring_north_west_1 west_in_0 west_in_1" intLanes=":ring_west_0_0 :ring_west_0_1 :ring_west_2_0 :ring_west_2_1 :ring_west_4_0 :ring_west_4_1" shape="170.30,209.87 176.79,209.22 175.68,205.40 175.01,202.48 174.79,200.00 175.01,197.52 175.68,194.60 176.79,190.78 170.30,190.13 169.32,192.06 168.61,192.73 167.76,193.21 166.76,193.50 165.63,193.60 165.63,206.40 167.76,206.79 168.61,207.27 169.32,207.94 169.88,208.81">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="100000" cont="0"/>
        <request index="4" response="000100" foes="000100" cont="0"/>
        <request index="5" response="001100" foes="001100" cont="0"/>
    </junction>
    <junction id="south_end" type="priority" x="200.00" y="30.00" incLanes="south_out_0 south_out_1" intLanes=":south_end_0_0" shape="200.00,30.00 193.60,30.00 200.00,30.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="west_end" type="priority" x="30.00" y="200.00" incLanes="west_out_0 west_out_1" intLanes=":west_end_0_0" shape="30.00,200.00 30.00,206.40 30.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="east_in" to="ring_east_north" fromLane="0" toLane="0" via=":ring_east_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="east_in" to="ring_east_north" fromLane="1" toLane="1" via=":ring_east_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="east_out" to="east_in" fromLane="1" toLane="1" via=":east_end_0_0" dir="t" state="M"/>
    <connection from="north_in" to="ring_north_west" fromLane="0" toLane="0" via=":ring_north_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="north_in" to="ring_north_west" fromLane="1" toLane="1" via=":ring_north_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="north_out" to="north_in" fromLane="1" toLane="1" via=":north_end_0_0" dir="t" state="M"/>
    <connection from="ring_east_north" to="north_out" fromLane="0" toLane="0" via=":ring_north_2_0" dir="r" state="M"/>
    <connection from="ring_east_north" to="north_out" fromLane="0" toLane="1" via=":ring_north_2_1" dir="r" state="M"/>
    <connection from="ring_east_north" to="ring_north_west" fromLane="0" toLane="0" via=":ring_north_4_0" dir="s" state="M"/>
    <connection from="ring_east_north" to="ring_north_west" fromLane="1" toLane="1" via=":ring_north_4_1" dir="s" state="M"/>
    <connection from="ring_north_west" to="west_out" fromLane="0" toLane="0" via=":ring_west_0_0" dir="r" state="M"/>
    <connection from="ring_north_west" to="west_out" fromLane="0" toLane="1" via=":ring_west_0_1" dir="r" state="M"/>
    <connection from="ring_north_west" to="ring_west_south" fromLane="0" toLane="0" via=":ring_west_2_0" dir="s" state="M"/>
    <connection from="ring_north_west" to="ring_west_south" fromLane="1" toLane="1" via=":ring_west_2_1" dir="s" state="M"/>
    <connection from="ring_south_east" to="east_out" fromLane="0" toLane="0" via=":ring_east_2_0" dir="r" state="M"/>
    <connection from="ring_south_east" to="east_out" fromLane="0" toLane="1" via=":ring_east_2_1" dir="r" state="M"/>
    <connection from="ring_south_east" to="ring_east_north" fromLane="0" toLane="0" via=":ring_east_4_0" dir="s" state="M"/>
    <connection from="ring_south_east" to="ring_east_north" fromLane="1" toLane="1" via=":ring_east_4_1" dir="s" state="M"/>
    <connection from="ring_west_south" to="south_out" fromLane="0" toLane="0" via=":ring_south_2_0" dir="r" state="M"/>
    <connection from="ring_west_south" to="south_out" fromLane="0" toLane="1" via=":ring_south_2_1" dir="r" state="M"/>
    <connection from="ring_west_south" to="ring_south_east" fromLane="0" toLane="0" via=":ring_south_4_0" dir="s" state="M"/>
    <connection from="ring_west_south" to="ring_south_east" fromLane="1" toLane="1" via=":ring_south_4_1" dir="s" state="M"/>
    <connection from="south_in" to="ring_south_east" fromLane="0" toLane="0" via=":ring_south_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="south_in" to="ring_south_east" fromLane="1" toLane="1" via=":ring_south_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="south_out" to="south_in" fromLane="1" toLane="1" via=":south_end_0_0" dir="t" state="M"/>
    <connection from="west_in" to="ring_west_south" fromLane="0" toLane="0" via=":ring_west_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="west_in" to="ring_west_south" fromLane="1" toLane="1" via=":ring_west_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="west_out" to="west_in" fromLane="1" toLane="1" via=":west_end_0_0" dir="t" state="M"/>

    <connection from=":east_end_0" to="east_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":north_end_0" to="north_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":ring_east_0" to="ring_east_north" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_east_0" to="ring_east_north" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_east_2" to="east_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_east_2" to="east_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_east_4" to="ring_east_north" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_east_4" to="ring_east_north" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_north_0" to="ring_north_west" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_north_0" to="ring_north_west" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_north_2" to="north_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_north_2" to="north_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_north_4" to="ring_north_west" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_north_4" to="ring_north_west" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_south_0" to="ring_south_east" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_south_0" to="ring_south_east" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_south_2" to="south_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_south_2" to="south_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_south_4" to="ring_south_east" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_south_4" to="ring_south_east" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_west_0" to="west_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_west_0" to="west_out" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":ring_west_2" to="ring_west_south" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_west_2" to="ring_west_south" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_west_4" to="ring_west_south" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring_west_4" to="ring_west_south" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":south_end_0" to="south_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":west_end_0" to="west_in" fromLane="0" toLane="1" dir="t" state="M"/>

    <roundabout nodes="ring_east ring_north ring_south ring_west" edges="ring_east_north ring_north_west ring_south_east ring_west_south"/>

</net>
