<?xml version="1.0" encoding="UTF-8"?>

<!-- built by networks/build.py with Eclipse SUMO netconvert 1.28.0 from the sources in networks/intersection/ -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="30.00,30.00,370.00,370.00" origBoundary="30.00,30.00,370.00,370.00" projParameter="!"/>

    <edge id=":centre_0" function="internal">
        <lane id=":centre_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":centre_1" function="internal">
        <lane id=":centre_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":centre_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":centre_3" function="internal">
        <lane id=":centre_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":centre_4" function="internal">
        <lane id=":centre_4_0" index="0" speed="3.65" length="1.44" shape="198.40,210.40 199.20,209.20"/>
    </edge>
    <edge id=":centre_20" function="internal">
        <lane id=":centre_20_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":centre_21" function="internal">
        <lane id=":centre_21_0" index="0" speed="3.65" length="3.23" shape="199.20,209.20 200.00,208.80 200.80,209.20 201.60,210.40"/>
    </edge>
    <edge id=":centre_5" function="internal">
        <lane id=":centre_5_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":centre_6" function="internal">
        <lane id=":centre_6_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":centre_6_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":centre_8" function="internal">
        <lane id=":centre_8_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":centre_9" function="internal">
        <lane id=":centre_9_0" index="0" speed="3.65" length="1.44" shape="210.40,201.60 209.20,200.80"/>
    </edge>
    <edge id=":centre_22" function="internal">
        <lane id=":centre_22_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":centre_23" function="internal">
        <lane id=":centre_23_0" index="0" speed="3.65" length="3.23" shape="209.20,200.80 208.80,200.00 209.20,199.20 210.40,198.40"/>
    </edge>
    <edge id=":centre_10" function="internal">
        <lane id=":centre_10_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":centre_11" function="internal">
        <lane id=":centre_11_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":centre_11_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":centre_13" function="internal">
        <lane id=":centre_13_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":centre_14" function="internal">
        <lane id=":centre_14_0" index="0" speed="3.65" length="1.44" shape="201.60,189.60 200.80,190.80"/>
    </edge>
    <edge id=":centre_24" function="internal">
        <lane id=":centre_24_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":centre_25" function="internal">
        <lane id=":centre_25_0" index="0" speed="3.65" length="3.23" shape="200.80,190.80 200.00,191.20 199.20,190.80 198.40,189.60"/>
    </edge>
    <edge id=":centre_15" function="internal">
        <lane id=":centre_15_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":centre_16" function="internal">
        <lane id=":centre_16_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":centre_16_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":centre_18" function="internal">
        <lane id=":centre_18_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":centre_19" function="internal">
        <lane id=":centre_19_0" index="0" speed="3.65" length="1.44" shape="189.60,198.40 190.80,199.20"/>
    </edge>
    <edge id=":centre_26" function="internal">
        <lane id=":centre_26_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":centre_27" function="internal">
        <lane id=":centre_27_0" index="0" speed="3.65" length="3.23" shape="190.80,199.20 191.20,200.00 190.80,200.80 189.60,201.60"/>
    </edge>
    <edge id=":east_end_0" function="internal">
        <lane id=":east_end_0_0" index="0" speed="3.65" length="4.67" shape="370.00,198.40 371.20,199.20 371.60,200.00 371.20,200.80 370.00,201.60"/>
    </edge>
    <edge id=":north_end_0" function="internal">
        <lane id=":north_end_0_0" index="0" speed="3.65" length="4.67" shape="201.60,370.00 200.80,371.20 200.00,371.60 199.20,371.20 198.40,370.00"/>
    </edge>
    <edge id=":south_end_0" function="internal">
        <lane id=":south_end_0_0" index="0" speed="3.65" length="4.67" shape="198.40,30.00 199.20,28.80 200.00,28.40 200.80,28.80 201.60,30.00"/>
    </edge>
    <edge id=":west_end_0" function="internal">
        <lane id=":west_end_0_0" index="0" speed="3.65" length="4.67" shape="30.00,201.60 28.80,200.80 28.40,200.00 28.80,199.20 30.00,198.40"/>
    </edge>

    <edge id="east_in" from="east_end" to="centre" priority="-1">
        <lane id="east_in_0" index="0" speed="13.89" length="159.60" shape="370.00,204.80 210.40,204.80"/>
        <lane id="east_in_1" index="1" speed="13.89" length="159.60" shape="370.00,201.60 210.40,201.60"/>
    </edge>
    <edge id="east_out" from="centre" to="east_end" priority="-1">
        <lane id="east_out_0" index="0" speed="13.89" length="159.60" shape="210.40,195.20 370.00,195.20"/>
        <lane id="east_out_1" index="1" speed="13.89" length="159.60" shape="210.40,198.40 370.00,198.40"/>
    </edge>
    <edge id="north_in" from="north_end" to="centre" priority="-1">
        <lane id="north_in_0" index="0" speed="13.89" length="159.60" shape="195.20,370.00 195.20,210.40"/>
        <lane id="north_in_1" index="1" speed="13.89" length="159.60" shape="198.40,370.00 198.40,210.40"/>
    </edge>
    <edge id="north_out" from="centre" to="north_end" priority="-1">
        <lane id="north_out_0" index="0" speed="13.89" length="159.60" shape="204.80,210.40 204.80,370.00"/>
        <lane id="north_out_1" index="1" speed="13.89" length="159.60" shape="201.60,210.40 201.60,370.00"/>
    </edge>
    <edge id="south_in" from="south_end" to="centre" priority="-1">
        <lane id="south_in_0" index="0" speed="13.89" length="159.60" shape="204.80,30.00 204.80,189.60"/>
        <lane id="south_in_1" index="1" speed="13.89" length="159.60" shape="201.60,30.00 201.60,189.60"/>
    </edge>
    <edge id="south_out" from="centre" to="south_end" priority="-1">
        <lane id="south_out_0" index="0" speed="13.89" length="159.60" shape="195.20,189.60 195.20,30.00"/>
        <lane id="south_out_1" index="1" speed="13.89" length="159.60" shape="198.40,189.60 198.40,30.00"/>
    </edge>
    <edge id="west_in" from="west_end" to="centre" priority="-1">
        <lane id="west_in_0" index="0" speed="13.89" length="159.60" shape="30.00,195.20 189.60,195.20"/>
        <lane id="west_in_1" index="1" speed="13.89" length="159.60" shape="30.00,198.40 189.60,198.40"/>
    </edge>
    <edge id="west_out" from="centre" to="west_end" priority="-1">
        <lane id="west_out_0" index="0" speed="13.89" length="159.60" shape="189.60,204.80 30.00,204.80"/>
        <lane id="west_out_1" index="1" speed="13.89" length="159.60" shape="189.60,201.60 30.00,201.60"/>
    </edge>

    <tlLogic id="centre" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>

    <junction id="centre" type="traffic_light" x="200.00" y="200.00" incLanes="north_in_0 north_in_1 east_in_0 east_in_1 south_in_0 south_in_1 west_in_0 west_in_1" intLanes=":centre_0_0 :centre_1_0 :centre_1_1 :centre_20_0 :centre_21_0 :centre_5_0 :centre_6_0 :centre_6_1 :centre_22_0 :centre_23_0 :centre_10_0 :centre_11_0 :centre_11_1 :centre_24_0 :centre_25_0 :centre_15_0 :centre_16_0 :centre_16_1 :centre_26_0 :centre_27_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="east_end" type="priority" x="370.00" y="200.00" incLanes="east_out_0 east_out_1" intLanes=":east_end_0_0" shape="370.00,200.00 370.00,193.60 370.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="north_end" type="priority" x="200.00" y="370.00" incLanes="north_out_0 north_out_1" intLanes=":north_end_0_0" shape="200.00,370.00 206.40,370.00 200.00,370.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="south_end" type="priority" x="200.00" y="30.00" incLanes="south_out_0 south_out_1" intLanes=":south_end_0_0" shape="200.00,30.00 193.60,30.00 200.00,30.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="west_end" type="priority" x="30.00" y="200.00" incLanes="west_out_0 west_out_1" intLanes=":west_end_0_0" shape="30.00,200.00 30.00,206.40 30.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":centre_20_0" type="internal" x="199.11" y="205.44" incLanes=":centre_3_0 south_in_0 south_in_1" intLanes=":centre_6_0 :centre_6_1 :centre_8_0 :centre_9_0 :centre_10_0 :centre_11_0 :centre_11_1 :centre_16_0 :centre_16_1 :centre_18_0"/>
    <junction id=":centre_21_0" type="internal" x="199.20" y="209.20" incLanes=":centre_4_0 east_in_0 south_in_0 south_in_1 west_in_1" intLanes=":centre_5_0 :centre_11_0 :centre_11_1 :centre_18_0"/>
    <junction id=":centre_22_0" type="internal" x="205.44" y="200.89" incLanes=":centre_8_0 west_in_0 west_in_1" intLanes=":centre_1_0 :centre_1_1 :centre_3_0 :centre_11_0 :centre_11_1 :centre_13_0 :centre_14_0 :centre_15_0 :centre_16_0 :centre_16_1"/>
    <junction id=":centre_23_0" type="internal" x="209.20" y="200.80" incLanes=":centre_9_0 north_in_1 south_in_0 west_in_0 west_in_1" intLanes=":centre_3_0 :centre_10_0 :centre_16_0 :centre_16_1"/>
    <junction id=":centre_24_0" type="internal" x="200.89" y="194.56" incLanes=":centre_13_0 north_in_0 north_in_1" intLanes=":centre_0_0 :centre_1_0 :centre_1_1 :centre_6_0 :centre_6_1 :centre_8_0 :centre_16_0 :centre_16_1 :centre_18_0 :centre_19_0"/>
    <junction id=":centre_25_0" type="internal" x="200.80" y="190.80" incLanes=":centre_14_0 east_in_1 north_in_0 north_in_1 west_in_0" intLanes=":centre_1_0 :centre_1_1 :centre_8_0 :centre_15_0"/>
    <junction id=":centre_26_0" type="internal" x="194.56" y="199.11" incLanes=":centre_18_0 east_in_0 east_in_1" intLanes=":centre_1_0 :centre_1_1 :centre_3_0 :centre_4_0 :centre_5_0 :centre_6_0 :centre_6_1 :centre_11_0 :centre_11_1 :centre_13_0"/>
    <junction id=":centre_27_0" type="internal" x="190.80" y="199.20" incLanes=":centre_19_0 east_in_0 east_in_1 north_in_0 south_in_1" intLanes=":centre_0_0 :centre_6_0 :centre_6_1 :centre_13_0"/>

    <connection from="east_in" to="north_out" fromLane="0" toLane="0" via=":centre_5_0" tl="centre" linkIndex="5" dir="r" state="o"/>
    <connection from="east_in" to="west_out" fromLane="0" toLane="0" via=":centre_6_0" tl="centre" linkIndex="6" dir="s" state="o"/>
    <connection from="east_in" to="west_out" fromLane="1" toLane="1" via=":centre_6_1" tl="centre" linkIndex="7" dir="s" state="o"/>
    <connection from="east_in" to="south_out" fromLane="1" toLane="1" via=":centre_8_0" tl="centre" linkIndex="8" dir="l" state="o"/>
    <connection from="east_in" to="east_out" fromLane="1" toLane="1" via=":centre_9_0" tl="centre" linkIndex="9" dir="t" state="o"/>
    <connection from="east_out" to="east_in" fromLane="1" toLane="1" via=":east_end_0_0" dir="t" state="M"/>
    <connection from="north_in" to="west_out" fromLane="0" toLane="0" via=":centre_0_0" tl="centre" linkIndex="0" dir="r" state="O"/>
    <connection from="north_in" to="south_out" fromLane="0" toLane="0" via=":centre_1_0" tl="centre" linkIndex="1" dir="s" state="O"/>
    <connection from="north_in" to="south_out" fromLane="1" toLane="1" via=":centre_1_1" tl="centre" linkIndex="2" dir="s" state="O"/>
    <connection from="north_in" to="east_out" fromLane="1" toLane="1" via=":centre_3_0" tl="centre" linkIndex="3" dir="l" state="o"/>
    <connection from="north_in" to="north_out" fromLane="1" toLane="1" via=":centre_4_0" tl="centre" linkIndex="4" dir="t" state="o"/>
    <connection from="north_out" to="north_in" fromLane="1" toLane="1" via=":north_end_0_0" dir="t" state="M"/>
    <connection from="south_in" to="east_out" fromLane="0" toLane="0" via=":centre_10_0" tl="centre" linkIndex="10" dir="r" state="O"/>
    <connection from="south_in" to="north_out" fromLane="0" toLane="0" via=":centre_11_0" tl="centre" linkIndex="11" dir="s" state="O"/>
    <connection from="south_in" to="north_out" fromLane="1" toLane="1" via=":centre_11_1" tl="centre" linkIndex="12" dir="s" state="O"/>
    <connection from="south_in" to="west_out" fromLane="1" toLane="1" via=":centre_13_0" tl="centre" linkIndex="13" dir="l" state="o"/>
    <connection from="south_in" to="south_out" fromLane="1" toLane="1" via=":centre_14_0" tl="centre" linkIndex="14" dir="t" state="o"/>
    <connection from="south_out" to="south_in" fromLane="1" toLane="1" via=":south_end_0_0" dir="t" state="M"/>
    <connection from="west_in" to="south_out" fromLane="0" toLane="0" via=":centre_15_0" tl="centre" linkIndex="15" dir="r" state="o"/>
    <connection from="west_in" to="east_out" fromLane="0" toLane="0" via=":centre_16_0" tl="centre" linkIndex="16" dir="s" state="o"/>
    <connection from="west_in" to="east_out" fromLane="1" toLane="1" via=":centre_16_1" tl="centre" linkIndex="17" dir="s" state="o"/>
    <connection from="west_in" to="north_out" fromLane="1" toLane="1" via=":centre_18_0" tl="centre" linkIndex="18" dir="l" state="o"/>
    <connection from="west_in" to="west_out" fromLane="1" toLane="1" via=":centre_19_0" tl="centre" linkIndex="19" dir="t" state="o"/>
    <connection from="west_out" to="west_in" fromLane="1" toLane="1" via=":west_end_0_0" dir="t" state="M"/>

    <connection from=":centre_0" to="west_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":centre_1" to="south_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_1" to="south_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":centre_3" to="east_out" fromLane="0" toLane="1" via=":centre_20_0" dir="l" state="m"/>
    <connection from=":centre_20" to="east_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":centre_4" to="north_out" fromLane="0" toLane="1" via=":centre_21_0" dir="t" state="m"/>
    <connection from=":centre_21" to="north_out" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":centre_5" to="north_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":centre_6" to="west_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_6" to="west_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":centre_8" to="south_out" fromLane="0" toLane="1" via=":centre_22_0" dir="l" state="m"/>
    <connection from=":centre_22" to="south_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":centre_9" to="east_out" fromLane="0" toLane="1" via=":centre_23_0" dir="t" state="m"/>
    <connection from=":centre_23" to="east_out" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":centre_10" to="east_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":centre_11" to="north_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_11" to="north_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":centre_13" to="west_out" fromLane="0" toLane="1" via=":centre_24_0" dir="l" state="m"/>
    <connection from=":centre_24" to="west_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":centre_14" to="south_out" fromLane="0" toLane="1" via=":centre_25_0" dir="t" state="m"/>
    <connection from=":centre_25" to="south_out" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":centre_15" to="south_out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":centre_16" to="east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":centre_16" to="east_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":centre_18" to="north_out" fromLane="0" toLane="1" via=":centre_26_0" dir="l" state="m"/>
    <connection from=":centre_26" to="north_out" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":centre_19" to="west_out" fromLane="0" toLane="1" via=":centre_27_0" dir="t" state="m"/>
    <connection from=":centre_27" to="west_out" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":east_end_0" to="east_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":north_end_0" to="north_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":south_end_0" to="south_in" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":west_end_0" to="west_in" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
