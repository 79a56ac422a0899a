<?xml version="1.0" encoding="UTF-8"?>

<!-- built by networks/build.py with Eclipse SUMO netgenerate 1.28.0 from the sources in networks/grid/ -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,300.00" origBoundary="0.00,0.00,300.00,300.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,110.40 -4.80,89.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,110.40 -1.60,89.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,110.40 -0.89,105.44"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,110.40 -0.80,109.20"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="14.34" shape="-0.89,105.44 -0.85,105.15 1.40,101.40 5.15,99.15 10.40,98.40"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="3.65" length="3.23" shape="-0.80,109.20 0.00,108.80 0.80,109.20 1.60,110.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="10.40,104.80 7.95,105.15 6.20,106.20 5.15,107.95 4.80,110.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.26" length="19.35" shape="10.40,101.60 5.15,100.85 1.40,98.60 -0.85,94.85 -1.60,89.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="3.65" length="4.67" shape="10.40,101.60 9.20,100.80 8.80,100.00 9.20,99.20 10.40,98.40"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="6.51" length="9.03" shape="4.80,89.60 5.15,92.05 6.20,93.80 7.95,94.85 10.40,95.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="13.89" length="20.80" shape="4.80,89.60 4.80,110.40"/>
        <lane id=":A1_8_1" index="1" speed="13.89" length="20.80" shape="1.60,89.60 1.60,110.40"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="3.65" length="1.44" shape="1.60,89.60 0.80,90.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="3.65" length="3.23" shape="0.80,90.80 0.00,91.20 -0.80,90.80 -1.60,89.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,210.40 -4.80,189.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,210.40 -0.89,205.44"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,210.40 -0.80,209.20"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="14.34" shape="-0.89,205.44 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="3.65" length="3.23" shape="-0.80,209.20 0.00,208.80 0.80,209.20 1.60,210.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.26" length="19.35" shape="10.40,201.60 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="3.65" length="4.67" shape="10.40,201.60 9.20,200.80 8.80,200.00 9.20,199.20 10.40,198.40"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="6.51" length="9.03" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="13.89" length="20.80" shape="4.80,189.60 4.80,210.40"/>
        <lane id=":A2_8_1" index="1" speed="13.89" length="20.80" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="3.65" length="1.44" shape="1.60,189.60 0.80,190.80"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="3.65" length="3.23" shape="0.80,190.80 0.00,191.20 -0.80,190.80 -1.60,189.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="8.96" length="18.06" shape="6.40,304.80 1.50,304.10 -2.00,302.00 -4.10,298.50 -4.80,293.60"/>
        <lane id=":A3_0_1" index="1" speed="7.66" length="12.90" shape="6.40,301.60 2.90,301.10 0.40,299.60 -1.10,297.10 -1.60,293.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="3.90" length="2.58" shape="4.80,293.60 4.90,294.30 5.20,294.80 5.70,295.10 6.40,295.20"/>
        <lane id=":A3_2_1" index="1" speed="6.08" length="7.74" shape="1.60,293.60 1.90,295.70 2.80,297.20 4.30,298.10 6.40,298.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="95.20,10.40 94.85,7.95 93.80,6.20 92.05,5.15 89.60,4.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.26" length="19.35" shape="98.40,10.40 99.15,5.15 101.40,1.40 105.15,-0.85 110.40,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="3.65" length="4.67" shape="98.40,10.40 99.20,9.20 100.00,8.80 100.80,9.20 101.60,10.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="110.40,4.80 107.95,5.15 106.20,6.20 105.15,7.95 104.80,10.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="20.80" shape="110.40,4.80 89.60,4.80"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="20.80" shape="110.40,1.60 89.60,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="3.65" length="1.44" shape="110.40,1.60 109.20,0.80"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="3.23" shape="109.20,0.80 108.80,0.00 109.20,-0.80 110.40,-1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="20.80" shape="89.60,-4.80 110.40,-4.80"/>
        <lane id=":B0_7_1" index="1" speed="13.89" length="20.80" shape="89.60,-1.60 110.40,-1.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="9.26" length="5.01" shape="89.60,-1.60 94.56,-0.89"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="3.65" length="1.44" shape="89.60,-1.60 90.80,-0.80"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="9.26" length="14.34" shape="94.56,-0.89 94.85,-0.85 98.60,1.40 100.85,5.15 101.60,10.40"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="3.65" length="3.23" shape="90.80,-0.80 91.20,0.00 90.80,0.80 89.60,1.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="95.20,110.40 94.85,107.95 93.80,106.20 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="95.20,110.40 95.20,89.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="98.40,110.40 98.40,89.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="98.40,110.40 99.11,105.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" shape="98.40,110.40 99.20,109.20"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.26" length="14.34" shape="99.11,105.44 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" shape="99.20,109.20 100.00,108.80 100.80,109.20 101.60,110.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" shape="110.40,104.80 107.95,105.15 106.20,106.20 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="20.80" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="20.80" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.26" length="19.35" shape="110.40,101.60 105.15,100.85 101.40,98.60 99.15,94.85 98.40,89.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="4.67" shape="110.40,101.60 109.20,100.80 108.80,100.00 109.20,99.20 110.40,98.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.51" length="9.03" shape="104.80,89.60 105.15,92.05 106.20,93.80 107.95,94.85 110.40,95.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="20.80" shape="104.80,89.60 104.80,110.40"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="20.80" shape="101.60,89.60 101.60,110.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.26" length="5.01" shape="101.60,89.60 100.89,94.56"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="1.44" shape="101.60,89.60 100.80,90.80"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="9.26" length="14.34" shape="100.89,94.56 100.85,94.85 98.60,98.60 94.85,100.85 89.60,101.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" shape="100.80,90.80 100.00,91.20 99.20,90.80 98.40,89.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.51" length="9.03" shape="89.60,95.20 92.05,94.85 93.80,93.80 94.85,92.05 95.20,89.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="20.80" shape="89.60,95.20 110.40,95.20"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="20.80" shape="89.60,98.40 110.40,98.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="19.35" shape="89.60,98.40 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="4.67" shape="89.60,98.40 90.80,99.20 91.20,100.00 90.80,100.80 89.60,101.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="95.20,210.40 94.85,207.95 93.80,206.20 92.05,205.15 89.60,204.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="95.20,210.40 95.20,189.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="98.40,210.40 98.40,189.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="98.40,210.40 99.11,205.44"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" shape="98.40,210.40 99.20,209.20"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.26" length="14.34" shape="99.11,205.44 99.15,205.15 101.40,201.40 105.15,199.15 110.40,198.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="99.20,209.20 100.00,208.80 100.80,209.20 101.60,210.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="110.40,204.80 107.95,205.15 106.20,206.20 105.15,207.95 104.80,210.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" shape="110.40,204.80 89.60,204.80"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" shape="110.40,201.60 89.60,201.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="19.35" shape="110.40,201.60 105.15,200.85 101.40,198.60 99.15,194.85 98.40,189.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="4.67" shape="110.40,201.60 109.20,200.80 108.80,200.00 109.20,199.20 110.40,198.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" shape="104.80,189.60 105.15,192.05 106.20,193.80 107.95,194.85 110.40,195.20"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="20.80" shape="104.80,189.60 104.80,210.40"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="20.80" shape="101.60,189.60 101.60,210.40"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.26" length="5.01" shape="101.60,189.60 100.89,194.56"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" shape="101.60,189.60 100.80,190.80"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="9.26" length="14.34" shape="100.89,194.56 100.85,194.85 98.60,198.60 94.85,200.85 89.60,201.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="100.80,190.80 100.00,191.20 99.20,190.80 98.40,189.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.51" length="9.03" shape="89.60,195.20 92.05,194.85 93.80,193.80 94.85,192.05 95.20,189.60"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="20.80" shape="89.60,195.20 110.40,195.20"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="20.80" shape="89.60,198.40 110.40,198.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="19.35" shape="89.60,198.40 94.85,199.15 98.60,201.40 100.85,205.15 101.60,210.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="4.67" shape="89.60,198.40 90.80,199.20 91.20,200.00 90.80,200.80 89.60,201.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.89" length="20.80" shape="110.40,304.80 89.60,304.80"/>
        <lane id=":B3_0_1" index="1" speed="13.89" length="20.80" shape="110.40,301.60 89.60,301.60"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="9.26" length="5.01" shape="110.40,301.60 105.44,300.89"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="3.65" length="1.44" shape="110.40,301.60 109.20,300.80"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="14.34" shape="105.44,300.89 105.15,300.85 101.40,298.60 99.15,294.85 98.40,289.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="3.65" length="3.23" shape="109.20,300.80 108.80,300.00 109.20,299.20 110.40,298.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="104.80,289.60 105.15,292.05 106.20,293.80 107.95,294.85 110.40,295.20"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.26" length="19.35" shape="101.60,289.60 100.85,294.85 98.60,298.60 94.85,300.85 89.60,301.60"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="3.65" length="4.67" shape="101.60,289.60 100.80,290.80 100.00,291.20 99.20,290.80 98.40,289.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="6.51" length="9.03" shape="89.60,295.20 92.05,294.85 93.80,293.80 94.85,292.05 95.20,289.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="13.89" length="20.80" shape="89.60,295.20 110.40,295.20"/>
        <lane id=":B3_8_1" index="1" speed="13.89" length="20.80" shape="89.60,298.40 110.40,298.40"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="3.65" length="1.44" shape="89.60,298.40 90.80,299.20"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="3.65" length="3.23" shape="90.80,299.20 91.20,300.00 90.80,300.80 89.60,301.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="9.26" length="19.35" shape="198.40,10.40 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="3.65" length="4.67" shape="198.40,10.40 199.20,9.20 200.00,8.80 200.80,9.20 201.60,10.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="20.80" shape="210.40,4.80 189.60,4.80"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="20.80" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="3.65" length="1.44" shape="210.40,1.60 209.20,0.80"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="3.23" shape="209.20,0.80 208.80,0.00 209.20,-0.80 210.40,-1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="20.80" shape="189.60,-4.80 210.40,-4.80"/>
        <lane id=":C0_7_1" index="1" speed="13.89" length="20.80" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="9.26" length="5.01" shape="189.60,-1.60 194.56,-0.89"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="3.65" length="1.44" shape="189.60,-1.60 190.80,-0.80"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="9.26" length="14.34" shape="194.56,-0.89 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="3.65" length="3.23" shape="190.80,-0.80 191.20,0.00 190.80,0.80 189.60,1.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,110.40 194.85,107.95 193.80,106.20 192.05,105.15 189.60,104.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="195.20,110.40 195.20,89.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="198.40,110.40 198.40,89.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="198.40,110.40 199.11,105.44"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" shape="198.40,110.40 199.20,109.20"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="9.26" length="14.34" shape="199.11,105.44 199.15,105.15 201.40,101.40 205.15,99.15 210.40,98.40"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" shape="199.20,109.20 200.00,108.80 200.80,109.20 201.60,110.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" shape="210.40,104.80 207.95,105.15 206.20,106.20 205.15,107.95 204.80,110.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="20.80" shape="210.40,104.80 189.60,104.80"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="20.80" shape="210.40,101.60 189.60,101.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="19.35" shape="210.40,101.60 205.15,100.85 201.40,98.60 199.15,94.85 198.40,89.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="4.67" shape="210.40,101.60 209.20,100.80 208.80,100.00 209.20,99.20 210.40,98.40"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.51" length="9.03" shape="204.80,89.60 205.15,92.05 206.20,93.80 207.95,94.85 210.40,95.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="20.80" shape="204.80,89.60 204.80,110.40"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="20.80" shape="201.60,89.60 201.60,110.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.26" length="5.01" shape="201.60,89.60 200.89,94.56"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="1.44" shape="201.60,89.60 200.80,90.80"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="9.26" length="14.34" shape="200.89,94.56 200.85,94.85 198.60,98.60 194.85,100.85 189.60,101.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" shape="200.80,90.80 200.00,91.20 199.20,90.80 198.40,89.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="6.51" length="9.03" shape="189.60,95.20 192.05,94.85 193.80,93.80 194.85,92.05 195.20,89.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="20.80" shape="189.60,95.20 210.40,95.20"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="20.80" shape="189.60,98.40 210.40,98.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="19.35" shape="189.60,98.40 194.85,99.15 198.60,101.40 200.85,105.15 201.60,110.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="4.67" shape="189.60,98.40 190.80,99.20 191.20,100.00 190.80,100.80 189.60,101.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" shape="198.40,210.40 199.20,209.20"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="199.20,209.20 200.00,208.80 200.80,209.20 201.60,210.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.26" length="19.35" shape="210.40,201.60 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="4.67" shape="210.40,201.60 209.20,200.80 208.80,200.00 209.20,199.20 210.40,198.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" shape="201.60,189.60 200.80,190.80"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="200.80,190.80 200.00,191.20 199.20,190.80 198.40,189.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="19.35" shape="189.60,198.40 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="4.67" shape="189.60,198.40 190.80,199.20 191.20,200.00 190.80,200.80 189.60,201.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.89" length="20.80" shape="210.40,304.80 189.60,304.80"/>
        <lane id=":C3_0_1" index="1" speed="13.89" length="20.80" shape="210.40,301.60 189.60,301.60"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="9.26" length="5.01" shape="210.40,301.60 205.44,300.89"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.65" length="1.44" shape="210.40,301.60 209.20,300.80"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="14.34" shape="205.44,300.89 205.15,300.85 201.40,298.60 199.15,294.85 198.40,289.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="3.65" length="3.23" shape="209.20,300.80 208.80,300.00 209.20,299.20 210.40,298.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="204.80,289.60 205.15,292.05 206.20,293.80 207.95,294.85 210.40,295.20"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="9.26" length="19.35" shape="201.60,289.60 200.85,294.85 198.60,298.60 194.85,300.85 189.60,301.60"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="3.65" length="4.67" shape="201.60,289.60 200.80,290.80 200.00,291.20 199.20,290.80 198.40,289.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="6.51" length="9.03" shape="189.60,295.20 192.05,294.85 193.80,293.80 194.85,292.05 195.20,289.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="13.89" length="20.80" shape="189.60,295.20 210.40,295.20"/>
        <lane id=":C3_8_1" index="1" speed="13.89" length="20.80" shape="189.60,298.40 210.40,298.40"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="3.65" length="1.44" shape="189.60,298.40 190.80,299.20"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="3.65" length="3.23" shape="190.80,299.20 191.20,300.00 190.80,300.80 189.60,301.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" shape="295.20,6.40 295.10,5.70 294.80,5.20 294.30,4.90 293.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="6.08" length="7.74" shape="298.40,6.40 298.10,4.30 297.20,2.80 295.70,1.90 293.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.96" length="18.06" shape="293.60,-4.80 298.50,-4.10 302.00,-2.00 304.10,1.50 304.80,6.40"/>
        <lane id=":D0_2_1" index="1" speed="7.66" length="12.90" shape="293.60,-1.60 297.10,-1.10 299.60,0.40 301.10,2.90 301.60,6.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="295.20,110.40 294.85,107.95 293.80,106.20 292.05,105.15 289.60,104.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="295.20,110.40 295.20,89.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="298.40,110.40 298.40,89.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="3.65" length="1.44" shape="298.40,110.40 299.20,109.20"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="3.65" length="3.23" shape="299.20,109.20 300.00,108.80 300.80,109.20 301.60,110.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="20.80" shape="304.80,89.60 304.80,110.40"/>
        <lane id=":D1_4_1" index="1" speed="13.89" length="20.80" shape="301.60,89.60 301.60,110.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="9.26" length="5.01" shape="301.60,89.60 300.89,94.56"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="3.65" length="1.44" shape="301.60,89.60 300.80,90.80"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="9.26" length="14.34" shape="300.89,94.56 300.85,94.85 298.60,98.60 294.85,100.85 289.60,101.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="3.65" length="3.23" shape="300.80,90.80 300.00,91.20 299.20,90.80 298.40,89.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="289.60,95.20 292.05,94.85 293.80,93.80 294.85,92.05 295.20,89.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="9.26" length="19.35" shape="289.60,98.40 294.85,99.15 298.60,101.40 300.85,105.15 301.60,110.40"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="3.65" length="4.67" shape="289.60,98.40 290.80,99.20 291.20,100.00 290.80,100.80 289.60,101.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="295.20,210.40 294.85,207.95 293.80,206.20 292.05,205.15 289.60,204.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="295.20,210.40 295.20,189.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="298.40,210.40 298.40,189.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="3.65" length="1.44" shape="298.40,210.40 299.20,209.20"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="3.65" length="3.23" shape="299.20,209.20 300.00,208.80 300.80,209.20 301.60,210.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="20.80" shape="304.80,189.60 304.80,210.40"/>
        <lane id=":D2_4_1" index="1" speed="13.89" length="20.80" shape="301.60,189.60 301.60,210.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="9.26" length="5.01" shape="301.60,189.60 300.89,194.56"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="3.65" length="1.44" shape="301.60,189.60 300.80,190.80"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="9.26" length="14.34" shape="300.89,194.56 300.85,194.85 298.60,198.60 294.85,200.85 289.60,201.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="3.65" length="3.23" shape="300.80,190.80 300.00,191.20 299.20,190.80 298.40,189.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="289.60,195.20 292.05,194.85 293.80,193.80 294.85,192.05 295.20,189.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="9.26" length="19.35" shape="289.60,198.40 294.85,199.15 298.60,201.40 300.85,205.15 301.60,210.40"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="3.65" length="4.67" shape="289.60,198.40 290.80,199.20 291.20,200.00 290.80,200.80 289.60,201.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="8.96" length="18.06" shape="304.80,293.60 304.10,298.50 302.00,302.00 298.50,304.10 293.60,304.80"/>
        <lane id=":D3_0_1" index="1" speed="7.66" length="12.90" shape="301.60,293.60 301.10,297.10 299.60,299.60 297.10,301.10 293.60,301.60"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="3.90" length="2.58" shape="293.60,295.20 294.30,295.10 294.80,294.80 295.10,294.30 295.20,293.60"/>
        <lane id=":D3_2_1" index="1" speed="6.08" length="7.74" shape="293.60,298.40 295.70,298.10 297.20,297.20 298.10,295.70 298.40,293.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="83.20" shape="4.80,6.40 4.80,89.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="83.20" shape="1.60,6.40 1.60,89.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="83.20" shape="6.40,-4.80 89.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="83.20" shape="6.40,-1.60 89.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="83.20" shape="-4.80,89.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="83.20" shape="-1.60,89.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="79.20" shape="4.80,110.40 4.80,189.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="79.20" shape="1.60,110.40 1.60,189.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="79.20" shape="10.40,95.20 89.60,95.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="79.20" shape="10.40,98.40 89.60,98.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="79.20" shape="-4.80,189.60 -4.80,110.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="79.20" shape="-1.60,189.60 -1.60,110.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="83.20" shape="4.80,210.40 4.80,293.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="83.20" shape="1.60,210.40 1.60,293.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="79.20" shape="10.40,195.20 89.60,195.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="79.20" shape="10.40,198.40 89.60,198.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="83.20" shape="-4.80,293.60 -4.80,210.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="83.20" shape="-1.60,293.60 -1.60,210.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="83.20" shape="6.40,295.20 89.60,295.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="83.20" shape="6.40,298.40 89.60,298.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="83.20" shape="89.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="83.20" shape="89.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="79.20" shape="104.80,10.40 104.80,89.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="79.20" shape="101.60,10.40 101.60,89.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="79.20" shape="110.40,-4.80 189.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="79.20" shape="110.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="79.20" shape="89.60,104.80 10.40,104.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="79.20" shape="89.60,101.60 10.40,101.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="79.20" shape="95.20,89.60 95.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="79.20" shape="98.40,89.60 98.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="79.20" shape="104.80,110.40 104.80,189.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="79.20" shape="101.60,110.40 101.60,189.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="79.20" shape="110.40,95.20 189.60,95.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="79.20" shape="110.40,98.40 189.60,98.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="79.20" shape="89.60,204.80 10.40,204.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="79.20" shape="89.60,201.60 10.40,201.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="79.20" shape="95.20,189.60 95.20,110.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="79.20" shape="98.40,189.60 98.40,110.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="79.20" shape="104.80,210.40 104.80,289.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="79.20" shape="101.60,210.40 101.60,289.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="79.20" shape="110.40,195.20 189.60,195.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="79.20" shape="110.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="83.20" shape="89.60,304.80 6.40,304.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="83.20" shape="89.60,301.60 6.40,301.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="79.20" shape="95.20,289.60 95.20,210.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="79.20" shape="98.40,289.60 98.40,210.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="79.20" shape="110.40,295.20 189.60,295.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="79.20" shape="110.40,298.40 189.60,298.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="79.20" shape="189.60,4.80 110.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="79.20" shape="189.60,1.60 110.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="79.20" shape="204.80,10.40 204.80,89.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="79.20" shape="201.60,10.40 201.60,89.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="83.20" shape="210.40,-4.80 293.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="83.20" shape="210.40,-1.60 293.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="79.20" shape="189.60,104.80 110.40,104.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="79.20" shape="189.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="79.20" shape="195.20,89.60 195.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="79.20" shape="198.40,89.60 198.40,10.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="79.20" shape="204.80,110.40 204.80,189.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="79.20" shape="201.60,110.40 201.60,189.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="79.20" shape="210.40,95.20 289.60,95.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="79.20" shape="210.40,98.40 289.60,98.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="79.20" shape="189.60,204.80 110.40,204.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="79.20" shape="189.60,201.60 110.40,201.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="79.20" shape="195.20,189.60 195.20,110.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="79.20" shape="198.40,189.60 198.40,110.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="79.20" shape="204.80,210.40 204.80,289.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="79.20" shape="201.60,210.40 201.60,289.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="79.20" shape="210.40,195.20 289.60,195.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="79.20" shape="210.40,198.40 289.60,198.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="79.20" shape="189.60,304.80 110.40,304.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="79.20" shape="189.60,301.60 110.40,301.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="79.20" shape="195.20,289.60 195.20,210.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="79.20" shape="198.40,289.60 198.40,210.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="83.20" shape="210.40,295.20 293.60,295.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="83.20" shape="210.40,298.40 293.60,298.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="83.20" shape="293.60,4.80 210.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="83.20" shape="293.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="83.20" shape="304.80,6.40 304.80,89.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="83.20" shape="301.60,6.40 301.60,89.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="79.20" shape="289.60,104.80 210.40,104.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="79.20" shape="289.60,101.60 210.40,101.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="83.20" shape="295.20,89.60 295.20,6.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="83.20" shape="298.40,89.60 298.40,6.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="79.20" shape="304.80,110.40 304.80,189.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="79.20" shape="301.60,110.40 301.60,189.60"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="79.20" shape="289.60,204.80 210.40,204.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="79.20" shape="289.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="79.20" shape="295.20,189.60 295.20,110.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="79.20" shape="298.40,189.60 298.40,110.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="83.20" shape="304.80,210.40 304.80,293.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="83.20" shape="301.60,210.40 301.60,293.60"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="83.20" shape="293.60,304.80 210.40,304.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="83.20" shape="293.60,301.60 210.40,301.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="83.20" shape="295.20,293.60 295.20,210.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="83.20" shape="298.40,293.60 298.40,210.40"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_11_0 :A1_12_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1 :A1_13_0" shape="-6.40,110.40 6.40,110.40 6.84,108.18 7.40,107.40 8.18,106.84 9.18,106.51 10.40,106.40 10.40,93.60 8.18,93.16 7.40,92.60 6.84,91.82 6.51,90.82 6.40,89.60 -6.40,89.60">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01100000000" foes="01101100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00000000100" foes="00000000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="200.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_11_0 :A2_12_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_8_1 :A2_13_0" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01100000000" foes="01101100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00000000100" foes="00000000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="A3" type="priority" x="0.00" y="300.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_2_1" shape="6.40,306.40 6.40,293.60 -6.40,293.60 -6.04,297.51 -4.98,300.71 -3.20,303.20 -0.71,304.98 2.49,306.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_11_0 :B0_7_0 :B0_7_1 :B0_12_0 :B0_13_0" shape="93.60,10.40 106.40,10.40 106.84,8.18 107.40,7.40 108.18,6.84 109.18,6.51 110.40,6.40 110.40,-6.40 89.60,-6.40 89.60,6.40 91.82,6.84 92.60,7.40 93.16,8.18 93.49,9.18">
        <request index="0"  response="00000110000" foes="00000110000" cont="0"/>
        <request index="1"  response="01110110000" foes="01111110000" cont="0"/>
        <request index="2"  response="01000000000" foes="01000000000" cont="0"/>
        <request index="3"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="4"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="6"  response="00110000010" foes="00110000010" cont="1"/>
        <request index="7"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="8"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="9"  response="00000110000" foes="00000110110" cont="1"/>
        <request index="10" response="00000110000" foes="00000110000" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_20_0 :B1_21_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_22_0 :B1_23_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0" shape="93.60,110.40 106.40,110.40 106.84,108.18 107.40,107.40 108.18,106.84 109.18,106.51 110.40,106.40 110.40,93.60 108.18,93.16 107.40,92.60 106.84,91.82 106.51,90.82 106.40,89.60 93.60,89.60 93.16,91.82 92.60,92.60 91.82,93.16 90.82,93.49 89.60,93.60 89.60,106.40 91.82,106.84 92.60,107.40 93.16,108.18 93.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="00000001100000000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000000000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="100.00" y="200.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_20_0 :B2_21_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_22_0 :B2_23_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0" shape="93.60,210.40 106.40,210.40 106.84,208.18 107.40,207.40 108.18,206.84 109.18,206.51 110.40,206.40 110.40,193.60 108.18,193.16 107.40,192.60 106.84,191.82 106.51,190.82 106.40,189.60 93.60,189.60 93.16,191.82 92.60,192.60 91.82,193.16 90.82,193.49 89.60,193.60 89.60,206.40 91.82,206.84 92.60,207.40 93.16,208.18 93.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="00000001100000000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000000000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="100.00" y="300.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_11_0 :B3_12_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_8_1 :B3_13_0" shape="110.40,306.40 110.40,293.60 108.18,293.16 107.40,292.60 106.84,291.82 106.51,290.82 106.40,289.60 93.60,289.60 93.16,291.82 92.60,292.60 91.82,293.16 90.82,293.49 89.60,293.60 89.60,306.40">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01100000000" foes="01101100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00000000100" foes="00000000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_11_0 :C0_7_0 :C0_7_1 :C0_12_0 :C0_13_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
        <request index="0"  response="00000110000" foes="00000110000" cont="0"/>
        <request index="1"  response="01110110000" foes="01111110000" cont="0"/>
        <request index="2"  response="01000000000" foes="01000000000" cont="0"/>
        <request index="3"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="4"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="5"  response="00000000000" foes="11000000011" cont="0"/>
        <request index="6"  response="00110000010" foes="00110000010" cont="1"/>
        <request index="7"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="8"  response="00000000000" foes="00001000010" cont="0"/>
        <request index="9"  response="00000110000" foes="00000110110" cont="1"/>
        <request index="10" response="00000110000" foes="00000110000" cont="1"/>
    </junction>
    <junction id="C1" type="priority" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_20_0 :C1_21_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_22_0 :C1_23_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0" shape="193.60,110.40 206.40,110.40 206.84,108.18 207.40,107.40 208.18,106.84 209.18,106.51 210.40,106.40 210.40,93.60 208.18,93.16 207.40,92.60 206.84,91.82 206.51,90.82 206.40,89.60 193.60,89.60 193.16,91.82 192.60,92.60 191.82,93.16 190.82,93.49 189.60,93.60 189.60,106.40 191.82,106.84 192.60,107.40 193.16,108.18 193.49,109.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="00000001100000000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000000000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="200.00" y="200.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_20_0 :C2_21_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_22_0 :C2_23_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="00000001100000000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000000000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="200.00" y="300.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_11_0 :C3_12_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_13_0" shape="210.40,306.40 210.40,293.60 208.18,293.16 207.40,292.60 206.84,291.82 206.51,290.82 206.40,289.60 193.60,289.60 193.16,291.82 192.60,292.60 191.82,293.16 190.82,293.49 189.60,293.60 189.60,306.40">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01100000000" foes="01101100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00000000100" foes="00000000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="D0" type="priority" x="300.00" y="0.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_2_1" shape="293.60,6.40 306.40,6.40 306.04,2.49 304.98,-0.71 303.20,-3.20 300.71,-4.98 297.51,-6.04 293.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="300.00" y="100.00" incLanes="D2D1_0 D2D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_11_0 :D1_4_0 :D1_4_1 :D1_12_0 :D1_13_0 :D1_8_0 :D1_9_0 :D1_10_0" shape="293.60,110.40 306.40,110.40 306.40,89.60 293.60,89.60 293.16,91.82 292.60,92.60 291.82,93.16 290.82,93.49 289.60,93.60 289.60,106.40 291.82,106.84 292.60,107.40 293.16,108.18 293.49,109.18">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="3"  response="01000110000" foes="01000110000" cont="1"/>
        <request index="4"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="5"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="6"  response="00000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="00000000110" foes="00000000110" cont="1"/>
        <request index="8"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="9"  response="00001110110" foes="00001111110" cont="0"/>
        <request index="10" response="00001000000" foes="00001000000" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="300.00" y="200.00" incLanes="D3D2_0 D3D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_11_0 :D2_4_0 :D2_4_1 :D2_12_0 :D2_13_0 :D2_8_0 :D2_9_0 :D2_10_0" shape="293.60,210.40 306.40,210.40 306.40,189.60 293.60,189.60 293.16,191.82 292.60,192.60 291.82,193.16 290.82,193.49 289.60,193.60 289.60,206.40 291.82,206.84 292.60,207.40 293.16,208.18 293.49,209.18">
        <request index="0"  response="00000000000" foes="00000000000" cont="0"/>
        <request index="1"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="2"  response="00000000000" foes="01111000000" cont="0"/>
        <request index="3"  response="01000110000" foes="01000110000" cont="1"/>
        <request index="4"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="5"  response="00000000000" foes="01000001000" cont="0"/>
        <request index="6"  response="00000000110" foes="11000000110" cont="1"/>
        <request index="7"  response="00000000110" foes="00000000110" cont="1"/>
        <request index="8"  response="00000000110" foes="00000000110" cont="0"/>
        <request index="9"  response="00001110110" foes="00001111110" cont="0"/>
        <request index="10" response="00001000000" foes="00001000000" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="300.00" y="300.00" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_2_0 :D3_2_1" shape="306.40,293.60 293.60,293.60 293.60,306.40 297.51,306.04 300.71,304.98 303.20,303.20 304.98,300.71 306.04,297.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_11_0" type="internal" x="-0.89" y="105.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1"/>
    <junction id=":A1_12_0" type="internal" x="-0.80" y="109.20" incLanes=":A1_3_0 A0A1_0 A0A1_1 B1A1_0" intLanes=":A1_4_0 :A1_8_0 :A1_8_1"/>
    <junction id=":A1_13_0" type="internal" x="0.80" y="90.80" incLanes=":A1_10_0 A2A1_0 A2A1_1 B1A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_5_0"/>
    <junction id=":A2_11_0" type="internal" x="-0.89" y="205.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_8_1"/>
    <junction id=":A2_12_0" type="internal" x="-0.80" y="209.20" incLanes=":A2_3_0 A1A2_0 A1A2_1 B2A2_0" intLanes=":A2_4_0 :A2_8_0 :A2_8_1"/>
    <junction id=":A2_13_0" type="internal" x="0.80" y="190.80" incLanes=":A2_10_0 A3A2_0 A3A2_1 B2A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_5_0"/>
    <junction id=":B0_11_0" type="internal" x="109.20" y="0.80" incLanes=":B0_6_0 A0B0_0 A0B0_1 B1B0_1" intLanes=":B0_1_0 :B0_7_0 :B0_7_1"/>
    <junction id=":B0_12_0" type="internal" x="94.56" y="-0.89" incLanes=":B0_9_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B0_13_0" type="internal" x="90.80" y="-0.80" incLanes=":B0_10_0 B1B0_0 C0B0_0 C0B0_1" intLanes=":B0_0_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_20_0" type="internal" x="99.11" y="105.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_16_0 :B1_16_1 :B1_18_0"/>
    <junction id=":B1_21_0" type="internal" x="99.20" y="109.20" incLanes=":B1_4_0 A1B1_1 B0B1_0 B0B1_1 C1B1_0" intLanes=":B1_5_0 :B1_11_0 :B1_11_1 :B1_18_0"/>
    <junction id=":B1_22_0" type="internal" x="100.89" y="94.56" incLanes=":B1_13_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_6_1 :B1_8_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0"/>
    <junction id=":B1_23_0" type="internal" x="100.80" y="90.80" incLanes=":B1_14_0 A1B1_0 B2B1_0 B2B1_1 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_8_0 :B1_15_0"/>
    <junction id=":B2_20_0" type="internal" x="99.11" y="205.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_16_0 :B2_16_1 :B2_18_0"/>
    <junction id=":B2_21_0" type="internal" x="99.20" y="209.20" incLanes=":B2_4_0 A2B2_1 B1B2_0 B1B2_1 C2B2_0" intLanes=":B2_5_0 :B2_11_0 :B2_11_1 :B2_18_0"/>
    <junction id=":B2_22_0" type="internal" x="100.89" y="194.56" incLanes=":B2_13_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_6_1 :B2_8_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0"/>
    <junction id=":B2_23_0" type="internal" x="100.80" y="190.80" incLanes=":B2_14_0 A2B2_0 B3B2_0 B3B2_1 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_8_0 :B2_15_0"/>
    <junction id=":B3_11_0" type="internal" x="105.44" y="300.89" incLanes=":B3_2_0 A3B3_0 A3B3_1" intLanes=":B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_8_1"/>
    <junction id=":B3_12_0" type="internal" x="109.20" y="300.80" incLanes=":B3_3_0 A3B3_0 A3B3_1 B2B3_0" intLanes=":B3_4_0 :B3_8_0 :B3_8_1"/>
    <junction id=":B3_13_0" type="internal" x="90.80" y="299.20" incLanes=":B3_10_0 B2B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_5_0"/>
    <junction id=":C0_11_0" type="internal" x="209.20" y="0.80" incLanes=":C0_6_0 B0C0_0 B0C0_1 C1C0_1" intLanes=":C0_1_0 :C0_7_0 :C0_7_1"/>
    <junction id=":C0_12_0" type="internal" x="194.56" y="-0.89" incLanes=":C0_9_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C0_13_0" type="internal" x="190.80" y="-0.80" incLanes=":C0_10_0 C1C0_0 D0C0_0 D0C0_1" intLanes=":C0_0_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_20_0" type="internal" x="199.11" y="105.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_16_0 :C1_16_1 :C1_18_0"/>
    <junction id=":C1_21_0" type="internal" x="199.20" y="109.20" incLanes=":C1_4_0 B1C1_1 C0C1_0 C0C1_1 D1C1_0" intLanes=":C1_5_0 :C1_11_0 :C1_11_1 :C1_18_0"/>
    <junction id=":C1_22_0" type="internal" x="200.89" y="94.56" incLanes=":C1_13_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_23_0" type="internal" x="200.80" y="90.80" incLanes=":C1_14_0 B1C1_0 C2C1_0 C2C1_1 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_15_0"/>
    <junction id=":C2_20_0" type="internal" x="199.11" y="205.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_16_0 :C2_16_1 :C2_18_0"/>
    <junction id=":C2_21_0" type="internal" x="199.20" y="209.20" incLanes=":C2_4_0 B2C2_1 C1C2_0 C1C2_1 D2C2_0" intLanes=":C2_5_0 :C2_11_0 :C2_11_1 :C2_18_0"/>
    <junction id=":C2_22_0" type="internal" x="200.89" y="194.56" incLanes=":C2_13_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_23_0" type="internal" x="200.80" y="190.80" incLanes=":C2_14_0 B2C2_0 C3C2_0 C3C2_1 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_15_0"/>
    <junction id=":C3_11_0" type="internal" x="205.44" y="300.89" incLanes=":C3_2_0 B3C3_0 B3C3_1" intLanes=":C3_5_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1"/>
    <junction id=":C3_12_0" type="internal" x="209.20" y="300.80" incLanes=":C3_3_0 B3C3_0 B3C3_1 C2C3_0" intLanes=":C3_4_0 :C3_8_0 :C3_8_1"/>
    <junction id=":C3_13_0" type="internal" x="190.80" y="299.20" incLanes=":C3_10_0 C2C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_5_0"/>
    <junction id=":D1_11_0" type="internal" x="299.20" y="109.20" incLanes=":D1_3_0 C1D1_1 D0D1_0 D0D1_1" intLanes=":D1_4_0 :D1_4_1 :D1_9_0"/>
    <junction id=":D1_12_0" type="internal" x="300.89" y="94.56" incLanes=":D1_6_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_13_0" type="internal" x="300.80" y="90.80" incLanes=":D1_7_0 C1D1_0 D2D1_0 D2D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_8_0"/>
    <junction id=":D2_11_0" type="internal" x="299.20" y="209.20" incLanes=":D2_3_0 C2D2_1 D1D2_0 D1D2_1" intLanes=":D2_4_0 :D2_4_1 :D2_9_0"/>
    <junction id=":D2_12_0" type="internal" x="300.89" y="194.56" incLanes=":D2_6_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_13_0" type="internal" x="300.80" y="190.80" incLanes=":D2_7_0 C2D2_0 D3D2_0 D3D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_8_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_7_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_8_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_8_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1A0" fromLane="1" toLane="1" via=":A1_10_0" dir="t" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_7_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_7_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_10_0" dir="t" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_7_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_8_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_8_1" dir="s" state="M"/>
    <connection from="A1A2" to="A2A1" fromLane="1" toLane="1" via=":A2_10_0" dir="t" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_19_0" dir="t" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" dir="t" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_1" dir="r" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_19_0" dir="t" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" dir="t" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_7_0" dir="r" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="s" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_1" dir="s" state="M"/>
    <connection from="A3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_10_0" dir="t" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1B0" fromLane="1" toLane="1" via=":B1_14_0" dir="t" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_7_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_7_1" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_10_0" dir="t" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_6_0" dir="t" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" dir="t" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_14_0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_15_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_16_1" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_19_0" dir="t" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_5_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_6_0" dir="t" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="t" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_0" dir="t" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_15_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_16_1" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_19_0" dir="t" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="t" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_7_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_1" dir="s" state="M"/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_10_0" dir="t" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_3_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_4_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_4_1" dir="s" state="M"/>
    <connection from="C0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_6_0" dir="t" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C0" fromLane="1" toLane="1" via=":C1_14_0" dir="t" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_1" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_0" dir="t" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="t" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_14_0" dir="t" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_8_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_10_0" dir="t" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" dir="t" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_6_0" dir="t" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_8_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_10_0" dir="t" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="t" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" dir="t" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_2_1" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_3_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_4_0" dir="s" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_4_1" dir="s" state="M"/>
    <connection from="D0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_6_0" dir="t" state="m"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_6_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" dir="t" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_1" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" dir="t" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_6_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" dir="t" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_1" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" dir="t" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" dir="s" state="M"/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" dir="t" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="l" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_1" dir="l" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_1" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_2_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" dir="t" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" dir="s" state="M"/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" dir="t" state="m"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_11_0" dir="l" state="m"/>
    <connection from=":A1_11" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_12_0" dir="t" state="m"/>
    <connection from=":A1_12" to="A1A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_8" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_10" to="A1A0" fromLane="0" toLane="1" via=":A1_13_0" dir="t" state="m"/>
    <connection from=":A1_13" to="A1A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_11_0" dir="l" state="m"/>
    <connection from=":A2_11" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_12_0" dir="t" state="m"/>
    <connection from=":A2_12" to="A2A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_8" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_10" to="A2A1" fromLane="0" toLane="1" via=":A2_13_0" dir="t" state="m"/>
    <connection from=":A2_13" to="A2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_4" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="1" via=":B0_11_0" dir="t" state="m"/>
    <connection from=":B0_11" to="B0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" via=":B0_12_0" dir="l" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_10" to="B0A0" fromLane="0" toLane="1" via=":B0_13_0" dir="t" state="m"/>
    <connection from=":B0_13" to="B0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_21_0" dir="t" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_14" to="B1B0" fromLane="0" toLane="1" via=":B1_23_0" dir="t" state="m"/>
    <connection from=":B1_23" to="B1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="1" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_19" to="B2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_12_0" dir="t" state="m"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_10" to="B3A3" fromLane="0" toLane="1" via=":B3_13_0" dir="t" state="m"/>
    <connection from=":B3_13" to="B3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_4" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="1" via=":C0_11_0" dir="t" state="m"/>
    <connection from=":C0_11" to="C0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_7" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_7" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" via=":C0_12_0" dir="l" state="m"/>
    <connection from=":C0_12" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_10" to="C0B0" fromLane="0" toLane="1" via=":C0_13_0" dir="t" state="m"/>
    <connection from=":C0_13" to="C0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="t" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_14" to="C1C0" fromLane="0" toLane="1" via=":C1_23_0" dir="t" state="m"/>
    <connection from=":C1_23" to="C1C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="1" via=":C3_11_0" dir="l" state="m"/>
    <connection from=":C3_11" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_12_0" dir="t" state="m"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="1" via=":C3_13_0" dir="t" state="m"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_11_0" dir="t" state="m"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="1" via=":D1_12_0" dir="l" state="m"/>
    <connection from=":D1_12" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_13_0" dir="t" state="m"/>
    <connection from=":D1_13" to="D1D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_10" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_11_0" dir="t" state="m"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="1" via=":D2_12_0" dir="l" state="m"/>
    <connection from=":D2_12" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_13_0" dir="t" state="m"/>
    <connection from=":D2_13" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_10" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
