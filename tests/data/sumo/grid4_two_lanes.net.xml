<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 15:02:22 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="80"/>
    </grid_network>

    <output>
        <output-file value="/tmp/grid4x2.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
    </building_defaults>

    <random_number>
        <seed value="3"/>
    </random_number>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,240.00,240.00" origBoundary="0.00,0.00,240.00,240.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,90.40 -4.80,69.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,90.40 -1.60,69.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,90.40 -0.89,85.44"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,90.40 -0.80,89.20"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="14.34" shape="-0.89,85.44 -0.85,85.15 1.40,81.40 5.15,79.15 10.40,78.40"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="3.65" length="3.23" shape="-0.80,89.20 0.00,88.80 0.80,89.20 1.60,90.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="10.40,84.80 7.95,85.15 6.20,86.20 5.15,87.95 4.80,90.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="9.26" length="19.35" shape="10.40,81.60 5.15,80.85 1.40,78.60 -0.85,74.85 -1.60,69.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="3.65" length="4.67" shape="10.40,81.60 9.20,80.80 8.80,80.00 9.20,79.20 10.40,78.40"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="6.51" length="9.03" shape="4.80,69.60 5.15,72.05 6.20,73.80 7.95,74.85 10.40,75.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="13.89" length="20.80" shape="4.80,69.60 4.80,90.40"/>
        <lane id=":A1_8_1" index="1" speed="13.89" length="20.80" shape="1.60,69.60 1.60,90.40"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="3.65" length="1.44" shape="1.60,69.60 0.80,70.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="3.65" length="3.23" shape="0.80,70.80 0.00,71.20 -0.80,70.80 -1.60,69.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,170.40 -4.80,149.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,170.40 -1.60,149.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,170.40 -0.89,165.44"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,170.40 -0.80,169.20"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="14.34" shape="-0.89,165.44 -0.85,165.15 1.40,161.40 5.15,159.15 10.40,158.40"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="3.65" length="3.23" shape="-0.80,169.20 0.00,168.80 0.80,169.20 1.60,170.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="10.40,164.80 7.95,165.15 6.20,166.20 5.15,167.95 4.80,170.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="9.26" length="19.35" shape="10.40,161.60 5.15,160.85 1.40,158.60 -0.85,154.85 -1.60,149.60"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="3.65" length="4.67" shape="10.40,161.60 9.20,160.80 8.80,160.00 9.20,159.20 10.40,158.40"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="6.51" length="9.03" shape="4.80,149.60 5.15,152.05 6.20,153.80 7.95,154.85 10.40,155.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="13.89" length="20.80" shape="4.80,149.60 4.80,170.40"/>
        <lane id=":A2_8_1" index="1" speed="13.89" length="20.80" shape="1.60,149.60 1.60,170.40"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="3.65" length="1.44" shape="1.60,149.60 0.80,150.80"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="3.65" length="3.23" shape="0.80,150.80 0.00,151.20 -0.80,150.80 -1.60,149.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="8.96" length="18.06" shape="6.40,244.80 1.50,244.10 -2.00,242.00 -4.10,238.50 -4.80,233.60"/>
        <lane id=":A3_0_1" index="1" speed="7.66" length="12.90" shape="6.40,241.60 2.90,241.10 0.40,239.60 -1.10,237.10 -1.60,233.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="3.90" length="2.58" shape="4.80,233.60 4.90,234.30 5.20,234.80 5.70,235.10 6.40,235.20"/>
        <lane id=":A3_2_1" index="1" speed="6.08" length="7.74" shape="1.60,233.60 1.90,235.70 2.80,237.20 4.30,238.10 6.40,238.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="75.20,10.40 74.85,7.95 73.80,6.20 72.05,5.15 69.60,4.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.26" length="19.35" shape="78.40,10.40 79.15,5.15 81.40,1.40 85.15,-0.85 90.40,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="3.65" length="4.67" shape="78.40,10.40 79.20,9.20 80.00,8.80 80.80,9.20 81.60,10.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="6.51" length="9.03" shape="90.40,4.80 87.95,5.15 86.20,6.20 85.15,7.95 84.80,10.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="13.89" length="20.80" shape="90.40,4.80 69.60,4.80"/>
        <lane id=":B0_4_1" index="1" speed="13.89" length="20.80" shape="90.40,1.60 69.60,1.60"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="3.65" length="1.44" shape="90.40,1.60 89.20,0.80"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="3.23" shape="89.20,0.80 88.80,0.00 89.20,-0.80 90.40,-1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="13.89" length="20.80" shape="69.60,-4.80 90.40,-4.80"/>
        <lane id=":B0_7_1" index="1" speed="13.89" length="20.80" shape="69.60,-1.60 90.40,-1.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="9.26" length="5.01" shape="69.60,-1.60 74.56,-0.89"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="3.65" length="1.44" shape="69.60,-1.60 70.80,-0.80"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="9.26" length="14.34" shape="74.56,-0.89 74.85,-0.85 78.60,1.40 80.85,5.15 81.60,10.40"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="3.65" length="3.23" shape="70.80,-0.80 71.20,0.00 70.80,0.80 69.60,1.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="75.20,90.40 74.85,87.95 73.80,86.20 72.05,85.15 69.60,84.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="75.20,90.40 75.20,69.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="78.40,90.40 78.40,69.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="78.40,90.40 79.11,85.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" shape="78.40,90.40 79.20,89.20"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.26" length="14.34" shape="79.11,85.44 79.15,85.15 81.40,81.40 85.15,79.15 90.40,78.40"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" shape="79.20,89.20 80.00,88.80 80.80,89.20 81.60,90.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" shape="90.40,84.80 87.95,85.15 86.20,86.20 85.15,87.95 84.80,90.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="20.80" shape="90.40,84.80 69.60,84.80"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="20.80" shape="90.40,81.60 69.60,81.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.26" length="19.35" shape="90.40,81.60 85.15,80.85 81.40,78.60 79.15,74.85 78.40,69.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="4.67" shape="90.40,81.60 89.20,80.80 88.80,80.00 89.20,79.20 90.40,78.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.51" length="9.03" shape="84.80,69.60 85.15,72.05 86.20,73.80 87.95,74.85 90.40,75.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="20.80" shape="84.80,69.60 84.80,90.40"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="20.80" shape="81.60,69.60 81.60,90.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.26" length="5.01" shape="81.60,69.60 80.89,74.56"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="1.44" shape="81.60,69.60 80.80,70.80"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="9.26" length="14.34" shape="80.89,74.56 80.85,74.85 78.60,78.60 74.85,80.85 69.60,81.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" shape="80.80,70.80 80.00,71.20 79.20,70.80 78.40,69.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.51" length="9.03" shape="69.60,75.20 72.05,74.85 73.80,73.80 74.85,72.05 75.20,69.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="20.80" shape="69.60,75.20 90.40,75.20"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="20.80" shape="69.60,78.40 90.40,78.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="19.35" shape="69.60,78.40 74.85,79.15 78.60,81.40 80.85,85.15 81.60,90.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="4.67" shape="69.60,78.40 70.80,79.20 71.20,80.00 70.80,80.80 69.60,81.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="75.20,170.40 74.85,167.95 73.80,166.20 72.05,165.15 69.60,164.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="75.20,170.40 75.20,149.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="78.40,170.40 78.40,149.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="78.40,170.40 79.11,165.44"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" shape="78.40,170.40 79.20,169.20"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.26" length="14.34" shape="79.11,165.44 79.15,165.15 81.40,161.40 85.15,159.15 90.40,158.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="79.20,169.20 80.00,168.80 80.80,169.20 81.60,170.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="90.40,164.80 87.95,165.15 86.20,166.20 85.15,167.95 84.80,170.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" shape="90.40,164.80 69.60,164.80"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" shape="90.40,161.60 69.60,161.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="19.35" shape="90.40,161.60 85.15,160.85 81.40,158.60 79.15,154.85 78.40,149.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="4.67" shape="90.40,161.60 89.20,160.80 88.80,160.00 89.20,159.20 90.40,158.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" shape="84.80,149.60 85.15,152.05 86.20,153.80 87.95,154.85 90.40,155.20"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="20.80" shape="84.80,149.60 84.80,170.40"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="20.80" shape="81.60,149.60 81.60,170.40"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.26" length="5.01" shape="81.60,149.60 80.89,154.56"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" shape="81.60,149.60 80.80,150.80"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="9.26" length="14.34" shape="80.89,154.56 80.85,154.85 78.60,158.60 74.85,160.85 69.60,161.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="80.80,150.80 80.00,151.20 79.20,150.80 78.40,149.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.51" length="9.03" shape="69.60,155.20 72.05,154.85 73.80,153.80 74.85,152.05 75.20,149.60"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="20.80" shape="69.60,155.20 90.40,155.20"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="20.80" shape="69.60,158.40 90.40,158.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="19.35" shape="69.60,158.40 74.85,159.15 78.60,161.40 80.85,165.15 81.60,170.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="4.67" shape="69.60,158.40 70.80,159.20 71.20,160.00 70.80,160.80 69.60,161.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.89" length="20.80" shape="90.40,244.80 69.60,244.80"/>
        <lane id=":B3_0_1" index="1" speed="13.89" length="20.80" shape="90.40,241.60 69.60,241.60"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="9.26" length="5.01" shape="90.40,241.60 85.44,240.89"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="3.65" length="1.44" shape="90.40,241.60 89.20,240.80"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="14.34" shape="85.44,240.89 85.15,240.85 81.40,238.60 79.15,234.85 78.40,229.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="3.65" length="3.23" shape="89.20,240.80 88.80,240.00 89.20,239.20 90.40,238.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" shape="84.80,229.60 85.15,232.05 86.20,233.80 87.95,234.85 90.40,235.20"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.26" length="19.35" shape="81.60,229.60 80.85,234.85 78.60,238.60 74.85,240.85 69.60,241.60"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="3.65" length="4.67" shape="81.60,229.60 80.80,230.80 80.00,231.20 79.20,230.80 78.40,229.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="6.51" length="9.03" shape="69.60,235.20 72.05,234.85 73.80,233.80 74.85,232.05 75.20,229.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="13.89" length="20.80" shape="69.60,235.20 90.40,235.20"/>
        <lane id=":B3_8_1" index="1" speed="13.89" length="20.80" shape="69.60,238.40 90.40,238.40"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="3.65" length="1.44" shape="69.60,238.40 70.80,239.20"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="3.65" length="3.23" shape="70.80,239.20 71.20,240.00 70.80,240.80 69.60,241.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="155.20,10.40 154.85,7.95 153.80,6.20 152.05,5.15 149.60,4.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="9.26" length="19.35" shape="158.40,10.40 159.15,5.15 161.40,1.40 165.15,-0.85 170.40,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="3.65" length="4.67" shape="158.40,10.40 159.20,9.20 160.00,8.80 160.80,9.20 161.60,10.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="6.51" length="9.03" shape="170.40,4.80 167.95,5.15 166.20,6.20 165.15,7.95 164.80,10.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="13.89" length="20.80" shape="170.40,4.80 149.60,4.80"/>
        <lane id=":C0_4_1" index="1" speed="13.89" length="20.80" shape="170.40,1.60 149.60,1.60"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="3.65" length="1.44" shape="170.40,1.60 169.20,0.80"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="3.23" shape="169.20,0.80 168.80,0.00 169.20,-0.80 170.40,-1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="13.89" length="20.80" shape="149.60,-4.80 170.40,-4.80"/>
        <lane id=":C0_7_1" index="1" speed="13.89" length="20.80" shape="149.60,-1.60 170.40,-1.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="9.26" length="5.01" shape="149.60,-1.60 154.56,-0.89"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="3.65" length="1.44" shape="149.60,-1.60 150.80,-0.80"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="9.26" length="14.34" shape="154.56,-0.89 154.85,-0.85 158.60,1.40 160.85,5.15 161.60,10.40"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="3.65" length="3.23" shape="150.80,-0.80 151.20,0.00 150.80,0.80 149.60,1.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="155.20,90.40 154.85,87.95 153.80,86.20 152.05,85.15 149.60,84.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="155.20,90.40 155.20,69.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="158.40,90.40 158.40,69.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="158.40,90.40 159.11,85.44"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" shape="158.40,90.40 159.20,89.20"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="9.26" length="14.34" shape="159.11,85.44 159.15,85.15 161.40,81.40 165.15,79.15 170.40,78.40"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" shape="159.20,89.20 160.00,88.80 160.80,89.20 161.60,90.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" shape="170.40,84.80 167.95,85.15 166.20,86.20 165.15,87.95 164.80,90.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="20.80" shape="170.40,84.80 149.60,84.80"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="20.80" shape="170.40,81.60 149.60,81.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="19.35" shape="170.40,81.60 165.15,80.85 161.40,78.60 159.15,74.85 158.40,69.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="4.67" shape="170.40,81.60 169.20,80.80 168.80,80.00 169.20,79.20 170.40,78.40"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.51" length="9.03" shape="164.80,69.60 165.15,72.05 166.20,73.80 167.95,74.85 170.40,75.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="20.80" shape="164.80,69.60 164.80,90.40"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="20.80" shape="161.60,69.60 161.60,90.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.26" length="5.01" shape="161.60,69.60 160.89,74.56"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="1.44" shape="161.60,69.60 160.80,70.80"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="9.26" length="14.34" shape="160.89,74.56 160.85,74.85 158.60,78.60 154.85,80.85 149.60,81.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" shape="160.80,70.80 160.00,71.20 159.20,70.80 158.40,69.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="6.51" length="9.03" shape="149.60,75.20 152.05,74.85 153.80,73.80 154.85,72.05 155.20,69.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="20.80" shape="149.60,75.20 170.40,75.20"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="20.80" shape="149.60,78.40 170.40,78.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="19.35" shape="149.60,78.40 154.85,79.15 158.60,81.40 160.85,85.15 161.60,90.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="4.67" shape="149.60,78.40 150.80,79.20 151.20,80.00 150.80,80.80 149.60,81.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="155.20,170.40 154.85,167.95 153.80,166.20 152.05,165.15 149.60,164.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="155.20,170.40 155.20,149.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="158.40,170.40 158.40,149.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="158.40,170.40 159.11,165.44"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" shape="158.40,170.40 159.20,169.20"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="9.26" length="14.34" shape="159.11,165.44 159.15,165.15 161.40,161.40 165.15,159.15 170.40,158.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="159.20,169.20 160.00,168.80 160.80,169.20 161.60,170.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="6.51" length="9.03" shape="170.40,164.80 167.95,165.15 166.20,166.20 165.15,167.95 164.80,170.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="20.80" shape="170.40,164.80 149.60,164.80"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="20.80" shape="170.40,161.60 149.60,161.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.26" length="19.35" shape="170.40,161.60 165.15,160.85 161.40,158.60 159.15,154.85 158.40,149.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="4.67" shape="170.40,161.60 169.20,160.80 168.80,160.00 169.20,159.20 170.40,158.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" shape="164.80,149.60 165.15,152.05 166.20,153.80 167.95,154.85 170.40,155.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="20.80" shape="164.80,149.60 164.80,170.40"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="20.80" shape="161.60,149.60 161.60,170.40"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.26" length="5.01" shape="161.60,149.60 160.89,154.56"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" shape="161.60,149.60 160.80,150.80"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="9.26" length="14.34" shape="160.89,154.56 160.85,154.85 158.60,158.60 154.85,160.85 149.60,161.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="160.80,150.80 160.00,151.20 159.20,150.80 158.40,149.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="6.51" length="9.03" shape="149.60,155.20 152.05,154.85 153.80,153.80 154.85,152.05 155.20,149.60"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="20.80" shape="149.60,155.20 170.40,155.20"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="20.80" shape="149.60,158.40 170.40,158.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="19.35" shape="149.60,158.40 154.85,159.15 158.60,161.40 160.85,165.15 161.60,170.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="4.67" shape="149.60,158.40 150.80,159.20 151.20,160.00 150.80,160.80 149.60,161.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.89" length="20.80" shape="170.40,244.80 149.60,244.80"/>
        <lane id=":C3_0_1" index="1" speed="13.89" length="20.80" shape="170.40,241.60 149.60,241.60"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="9.26" length="5.01" shape="170.40,241.60 165.44,240.89"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.65" length="1.44" shape="170.40,241.60 169.20,240.80"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="14.34" shape="165.44,240.89 165.15,240.85 161.40,238.60 159.15,234.85 158.40,229.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="3.65" length="3.23" shape="169.20,240.80 168.80,240.00 169.20,239.20 170.40,238.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" shape="164.80,229.60 165.15,232.05 166.20,233.80 167.95,234.85 170.40,235.20"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="9.26" length="19.35" shape="161.60,229.60 160.85,234.85 158.60,238.60 154.85,240.85 149.60,241.60"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="3.65" length="4.67" shape="161.60,229.60 160.80,230.80 160.00,231.20 159.20,230.80 158.40,229.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="6.51" length="9.03" shape="149.60,235.20 152.05,234.85 153.80,233.80 154.85,232.05 155.20,229.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="13.89" length="20.80" shape="149.60,235.20 170.40,235.20"/>
        <lane id=":C3_8_1" index="1" speed="13.89" length="20.80" shape="149.60,238.40 170.40,238.40"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="3.65" length="1.44" shape="149.60,238.40 150.80,239.20"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="3.65" length="3.23" shape="150.80,239.20 151.20,240.00 150.80,240.80 149.60,241.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" shape="235.20,6.40 235.10,5.70 234.80,5.20 234.30,4.90 233.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="6.08" length="7.74" shape="238.40,6.40 238.10,4.30 237.20,2.80 235.70,1.90 233.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.96" length="18.06" shape="233.60,-4.80 238.50,-4.10 242.00,-2.00 244.10,1.50 244.80,6.40"/>
        <lane id=":D0_2_1" index="1" speed="7.66" length="12.90" shape="233.60,-1.60 237.10,-1.10 239.60,0.40 241.10,2.90 241.60,6.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="235.20,90.40 234.85,87.95 233.80,86.20 232.05,85.15 229.60,84.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="235.20,90.40 235.20,69.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="238.40,90.40 238.40,69.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="3.65" length="1.44" shape="238.40,90.40 239.20,89.20"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="3.65" length="3.23" shape="239.20,89.20 240.00,88.80 240.80,89.20 241.60,90.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="20.80" shape="244.80,69.60 244.80,90.40"/>
        <lane id=":D1_4_1" index="1" speed="13.89" length="20.80" shape="241.60,69.60 241.60,90.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="9.26" length="5.01" shape="241.60,69.60 240.89,74.56"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="3.65" length="1.44" shape="241.60,69.60 240.80,70.80"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="9.26" length="14.34" shape="240.89,74.56 240.85,74.85 238.60,78.60 234.85,80.85 229.60,81.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="3.65" length="3.23" shape="240.80,70.80 240.00,71.20 239.20,70.80 238.40,69.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="229.60,75.20 232.05,74.85 233.80,73.80 234.85,72.05 235.20,69.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="9.26" length="19.35" shape="229.60,78.40 234.85,79.15 238.60,81.40 240.85,85.15 241.60,90.40"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="3.65" length="4.67" shape="229.60,78.40 230.80,79.20 231.20,80.00 230.80,80.80 229.60,81.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="235.20,170.40 234.85,167.95 233.80,166.20 232.05,165.15 229.60,164.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="235.20,170.40 235.20,149.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="238.40,170.40 238.40,149.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="3.65" length="1.44" shape="238.40,170.40 239.20,169.20"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="3.65" length="3.23" shape="239.20,169.20 240.00,168.80 240.80,169.20 241.60,170.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="20.80" shape="244.80,149.60 244.80,170.40"/>
        <lane id=":D2_4_1" index="1" speed="13.89" length="20.80" shape="241.60,149.60 241.60,170.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="9.26" length="5.01" shape="241.60,149.60 240.89,154.56"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="3.65" length="1.44" shape="241.60,149.60 240.80,150.80"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="9.26" length="14.34" shape="240.89,154.56 240.85,154.85 238.60,158.60 234.85,160.85 229.60,161.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="3.65" length="3.23" shape="240.80,150.80 240.00,151.20 239.20,150.80 238.40,149.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="229.60,155.20 232.05,154.85 233.80,153.80 234.85,152.05 235.20,149.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="9.26" length="19.35" shape="229.60,158.40 234.85,159.15 238.60,161.40 240.85,165.15 241.60,170.40"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="3.65" length="4.67" shape="229.60,158.40 230.80,159.20 231.20,160.00 230.80,160.80 229.60,161.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="8.96" length="18.06" shape="244.80,233.60 244.10,238.50 242.00,242.00 238.50,244.10 233.60,244.80"/>
        <lane id=":D3_0_1" index="1" speed="7.66" length="12.90" shape="241.60,233.60 241.10,237.10 239.60,239.60 237.10,241.10 233.60,241.60"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="3.90" length="2.58" shape="233.60,235.20 234.30,235.10 234.80,234.80 235.10,234.30 235.20,233.60"/>
        <lane id=":D3_2_1" index="1" speed="6.08" length="7.74" shape="233.60,238.40 235.70,238.10 237.20,237.20 238.10,235.70 238.40,233.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="63.20" shape="4.80,6.40 4.80,69.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="63.20" shape="1.60,6.40 1.60,69.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="63.20" shape="6.40,-4.80 69.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="63.20" shape="6.40,-1.60 69.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="63.20" shape="-4.80,69.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="63.20" shape="-1.60,69.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="59.20" shape="4.80,90.40 4.80,149.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="59.20" shape="1.60,90.40 1.60,149.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="59.20" shape="10.40,75.20 69.60,75.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="59.20" shape="10.40,78.40 69.60,78.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="59.20" shape="-4.80,149.60 -4.80,90.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="59.20" shape="-1.60,149.60 -1.60,90.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="63.20" shape="4.80,170.40 4.80,233.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="63.20" shape="1.60,170.40 1.60,233.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="59.20" shape="10.40,155.20 69.60,155.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="59.20" shape="10.40,158.40 69.60,158.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="63.20" shape="-4.80,233.60 -4.80,170.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="63.20" shape="-1.60,233.60 -1.60,170.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="63.20" shape="6.40,235.20 69.60,235.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="63.20" shape="6.40,238.40 69.60,238.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="63.20" shape="69.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="63.20" shape="69.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="59.20" shape="84.80,10.40 84.80,69.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="59.20" shape="81.60,10.40 81.60,69.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="59.20" shape="90.40,-4.80 149.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="59.20" shape="90.40,-1.60 149.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="59.20" shape="69.60,84.80 10.40,84.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="59.20" shape="69.60,81.60 10.40,81.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="59.20" shape="75.20,69.60 75.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="59.20" shape="78.40,69.60 78.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="59.20" shape="84.80,90.40 84.80,149.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="59.20" shape="81.60,90.40 81.60,149.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="59.20" shape="90.40,75.20 149.60,75.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="59.20" shape="90.40,78.40 149.60,78.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="59.20" shape="69.60,164.80 10.40,164.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="59.20" shape="69.60,161.60 10.40,161.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="59.20" shape="75.20,149.60 75.20,90.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="59.20" shape="78.40,149.60 78.40,90.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="59.20" shape="84.80,170.40 84.80,229.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="59.20" shape="81.60,170.40 81.60,229.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="59.20" shape="90.40,155.20 149.60,155.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="59.20" shape="90.40,158.40 149.60,158.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="63.20" shape="69.60,244.80 6.40,244.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="63.20" shape="69.60,241.60 6.40,241.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="59.20" shape="75.20,229.60 75.20,170.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="59.20" shape="78.40,229.60 78.40,170.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="59.20" shape="90.40,235.20 149.60,235.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="59.20" shape="90.40,238.40 149.60,238.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="59.20" shape="149.60,4.80 90.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="59.20" shape="149.60,1.60 90.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="59.20" shape="164.80,10.40 164.80,69.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="59.20" shape="161.60,10.40 161.60,69.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="63.20" shape="170.40,-4.80 233.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="63.20" shape="170.40,-1.60 233.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="59.20" shape="149.60,84.80 90.40,84.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="59.20" shape="149.60,81.60 90.40,81.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="59.20" shape="155.20,69.60 155.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="59.20" shape="158.40,69.60 158.40,10.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="59.20" shape="164.80,90.40 164.80,149.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="59.20" shape="161.60,90.40 161.60,149.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="59.20" shape="170.40,75.20 229.60,75.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="59.20" shape="170.40,78.40 229.60,78.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="59.20" shape="149.60,164.80 90.40,164.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="59.20" shape="149.60,161.60 90.40,161.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="59.20" shape="155.20,149.60 155.20,90.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="59.20" shape="158.40,149.60 158.40,90.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="59.20" shape="164.80,170.40 164.80,229.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="59.20" shape="161.60,170.40 161.60,229.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="59.20" shape="170.40,155.20 229.60,155.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="59.20" shape="170.40,158.40 229.60,158.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="59.20" shape="149.60,244.80 90.40,244.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="59.20" shape="149.60,241.60 90.40,241.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="59.20" shape="155.20,229.60 155.20,170.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="59.20" shape="158.40,229.60 158.40,170.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="63.20" shape="170.40,235.20 233.60,235.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="63.20" shape="170.40,238.40 233.60,238.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="63.20" shape="233.60,4.80 170.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="63.20" shape="233.60,1.60 170.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="63.20" shape="244.80,6.40 244.80,69.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="63.20" shape="241.60,6.40 241.60,69.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="59.20" shape="229.60,84.80 170.40,84.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="59.20" shape="229.60,81.60 170.40,81.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="63.20" shape="235.20,69.60 235.20,6.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="63.20" shape="238.40,69.60 238.40,6.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="59.20" shape="244.80,90.40 244.80,149.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="59.20" shape="241.60,90.40 241.60,149.60"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="59.20" shape="229.60,164.80 170.40,164.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="59.20" shape="229.60,161.60 170.40,161.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="59.20" shape="235.20,149.60 235.20,90.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="59.20" shape="238.40,149.60 238.40,90.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="63.20" shape="244.80,170.40 244.80,233.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="63.20" shape="241.60,170.40 241.60,233.60"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="63.20" shape="233.60,244.80 170.40,244.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="63.20" shape="233.60,241.60 170.40,241.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="63.20" shape="235.20,233.60 235.20,170.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="63.20" shape="238.40,233.60 238.40,170.40"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="80.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_11_0 :A1_12_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1 :A1_13_0" shape="-6.40,90.40 6.40,90.40 6.84,88.18 7.40,87.40 8.18,86.84 9.18,86.51 10.40,86.40 10.40,73.60 8.18,73.16 7.40,72.60 6.84,71.82 6.51,70.82 6.40,69.60 -6.40,69.60">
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
    <junction id="A2" type="priority" x="0.00" y="160.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_11_0 :A2_12_0 :A2_4_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_8_1 :A2_13_0" shape="-6.40,170.40 6.40,170.40 6.84,168.18 7.40,167.40 8.18,166.84 9.18,166.51 10.40,166.40 10.40,153.60 8.18,153.16 7.40,152.60 6.84,151.82 6.51,150.82 6.40,149.60 -6.40,149.60">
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
    <junction id="A3" type="priority" x="0.00" y="240.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_2_1" shape="6.40,246.40 6.40,233.60 -6.40,233.60 -6.04,237.51 -4.98,240.71 -3.20,243.20 -0.71,244.98 2.49,246.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="80.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1 :B0_11_0 :B0_7_0 :B0_7_1 :B0_12_0 :B0_13_0" shape="73.60,10.40 86.40,10.40 86.84,8.18 87.40,7.40 88.18,6.84 89.18,6.51 90.40,6.40 90.40,-6.40 69.60,-6.40 69.60,6.40 71.82,6.84 72.60,7.40 73.16,8.18 73.49,9.18">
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
    <junction id="B1" type="priority" x="80.00" y="80.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_20_0 :B1_21_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_22_0 :B1_23_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0" shape="73.60,90.40 86.40,90.40 86.84,88.18 87.40,87.40 88.18,86.84 89.18,86.51 90.40,86.40 90.40,73.60 88.18,73.16 87.40,72.60 86.84,71.82 86.51,70.82 86.40,69.60 73.60,69.60 73.16,71.82 72.60,72.60 71.82,73.16 70.82,73.49 69.60,73.60 69.60,86.40 71.82,86.84 72.60,87.40 73.16,88.18 73.49,89.18">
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
    <junction id="B2" type="priority" x="80.00" y="160.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_20_0 :B2_21_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_22_0 :B2_23_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0" shape="73.60,170.40 86.40,170.40 86.84,168.18 87.40,167.40 88.18,166.84 89.18,166.51 90.40,166.40 90.40,153.60 88.18,153.16 87.40,152.60 86.84,151.82 86.51,150.82 86.40,149.60 73.60,149.60 73.16,151.82 72.60,152.60 71.82,153.16 70.82,153.49 69.60,153.60 69.60,166.40 71.82,166.84 72.60,167.40 73.16,168.18 73.49,169.18">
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
    <junction id="B3" type="priority" x="80.00" y="240.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_11_0 :B3_12_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_8_1 :B3_13_0" shape="90.40,246.40 90.40,233.60 88.18,233.16 87.40,232.60 86.84,231.82 86.51,230.82 86.40,229.60 73.60,229.60 73.16,231.82 72.60,232.60 71.82,233.16 70.82,233.49 69.60,233.60 69.60,246.40">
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
    <junction id="C0" type="priority" x="160.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1 :C0_11_0 :C0_7_0 :C0_7_1 :C0_12_0 :C0_13_0" shape="153.60,10.40 166.40,10.40 166.84,8.18 167.40,7.40 168.18,6.84 169.18,6.51 170.40,6.40 170.40,-6.40 149.60,-6.40 149.60,6.40 151.82,6.84 152.60,7.40 153.16,8.18 153.49,9.18">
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
    <junction id="C1" type="priority" x="160.00" y="80.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_20_0 :C1_21_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_22_0 :C1_23_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0" shape="153.60,90.40 166.40,90.40 166.84,88.18 167.40,87.40 168.18,86.84 169.18,86.51 170.40,86.40 170.40,73.60 168.18,73.16 167.40,72.60 166.84,71.82 166.51,70.82 166.40,69.60 153.60,69.60 153.16,71.82 152.60,72.60 151.82,73.16 150.82,73.49 149.60,73.60 149.60,86.40 151.82,86.84 152.60,87.40 153.16,88.18 153.49,89.18">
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
    <junction id="C2" type="priority" x="160.00" y="160.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_20_0 :C2_21_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_22_0 :C2_23_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0" shape="153.60,170.40 166.40,170.40 166.84,168.18 167.40,167.40 168.18,166.84 169.18,166.51 170.40,166.40 170.40,153.60 168.18,153.16 167.40,152.60 166.84,151.82 166.51,150.82 166.40,149.60 153.60,149.60 153.16,151.82 152.60,152.60 151.82,153.16 150.82,153.49 149.60,153.60 149.60,166.40 151.82,166.84 152.60,167.40 153.16,168.18 153.49,169.18">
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
    <junction id="C3" type="priority" x="160.00" y="240.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_11_0 :C3_12_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1 :C3_13_0" shape="170.40,246.40 170.40,233.60 168.18,233.16 167.40,232.60 166.84,231.82 166.51,230.82 166.40,229.60 153.60,229.60 153.16,231.82 152.60,232.60 151.82,233.16 150.82,233.49 149.60,233.60 149.60,246.40">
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
    <junction id="D0" type="priority" x="240.00" y="0.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_2_1" shape="233.60,6.40 246.40,6.40 246.04,2.49 244.98,-0.71 243.20,-3.20 240.71,-4.98 237.51,-6.04 233.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="240.00" y="80.00" incLanes="D2D1_0 D2D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_11_0 :D1_4_0 :D1_4_1 :D1_12_0 :D1_13_0 :D1_8_0 :D1_9_0 :D1_10_0" shape="233.60,90.40 246.40,90.40 246.40,69.60 233.60,69.60 233.16,71.82 232.60,72.60 231.82,73.16 230.82,73.49 229.60,73.60 229.60,86.40 231.82,86.84 232.60,87.40 233.16,88.18 233.49,89.18">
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
    <junction id="D2" type="priority" x="240.00" y="160.00" incLanes="D3D2_0 D3D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_11_0 :D2_4_0 :D2_4_1 :D2_12_0 :D2_13_0 :D2_8_0 :D2_9_0 :D2_10_0" shape="233.60,170.40 246.40,170.40 246.40,149.60 233.60,149.60 233.16,151.82 232.60,152.60 231.82,153.16 230.82,153.49 229.60,153.60 229.60,166.40 231.82,166.84 232.60,167.40 233.16,168.18 233.49,169.18">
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
    <junction id="D3" type="priority" x="240.00" y="240.00" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_2_0 :D3_2_1" shape="246.40,233.60 233.60,233.60 233.60,246.40 237.51,246.04 240.71,244.98 243.20,243.20 244.98,240.71 246.04,237.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_11_0" type="internal" x="-0.89" y="85.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_8_1"/>
    <junction id=":A1_12_0" type="internal" x="-0.80" y="89.20" incLanes=":A1_3_0 A0A1_0 A0A1_1 B1A1_0" intLanes=":A1_4_0 :A1_8_0 :A1_8_1"/>
    <junction id=":A1_13_0" type="internal" x="0.80" y="70.80" incLanes=":A1_10_0 A2A1_0 A2A1_1 B1A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_5_0"/>
    <junction id=":A2_11_0" type="internal" x="-0.89" y="165.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_8_1"/>
    <junction id=":A2_12_0" type="internal" x="-0.80" y="169.20" incLanes=":A2_3_0 A1A2_0 A1A2_1 B2A2_0" intLanes=":A2_4_0 :A2_8_0 :A2_8_1"/>
    <junction id=":A2_13_0" type="internal" x="0.80" y="150.80" incLanes=":A2_10_0 A3A2_0 A3A2_1 B2A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_5_0"/>
    <junction id=":B0_11_0" type="internal" x="89.20" y="0.80" incLanes=":B0_6_0 A0B0_0 A0B0_1 B1B0_1" intLanes=":B0_1_0 :B0_7_0 :B0_7_1"/>
    <junction id=":B0_12_0" type="internal" x="74.56" y="-0.89" incLanes=":B0_9_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B0_13_0" type="internal" x="70.80" y="-0.80" incLanes=":B0_10_0 B1B0_0 C0B0_0 C0B0_1" intLanes=":B0_0_0 :B0_4_0 :B0_4_1"/>
    <junction id=":B1_20_0" type="internal" x="79.11" y="85.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_16_0 :B1_16_1 :B1_18_0"/>
    <junction id=":B1_21_0" type="internal" x="79.20" y="89.20" incLanes=":B1_4_0 A1B1_1 B0B1_0 B0B1_1 C1B1_0" intLanes=":B1_5_0 :B1_11_0 :B1_11_1 :B1_18_0"/>
    <junction id=":B1_22_0" type="internal" x="80.89" y="74.56" incLanes=":B1_13_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_6_1 :B1_8_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0"/>
    <junction id=":B1_23_0" type="internal" x="80.80" y="70.80" incLanes=":B1_14_0 A1B1_0 B2B1_0 B2B1_1 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_8_0 :B1_15_0"/>
    <junction id=":B2_20_0" type="internal" x="79.11" y="165.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_16_0 :B2_16_1 :B2_18_0"/>
    <junction id=":B2_21_0" type="internal" x="79.20" y="169.20" incLanes=":B2_4_0 A2B2_1 B1B2_0 B1B2_1 C2B2_0" intLanes=":B2_5_0 :B2_11_0 :B2_11_1 :B2_18_0"/>
    <junction id=":B2_22_0" type="internal" x="80.89" y="154.56" incLanes=":B2_13_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_6_1 :B2_8_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0"/>
    <junction id=":B2_23_0" type="internal" x="80.80" y="150.80" incLanes=":B2_14_0 A2B2_0 B3B2_0 B3B2_1 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_8_0 :B2_15_0"/>
    <junction id=":B3_11_0" type="internal" x="85.44" y="240.89" incLanes=":B3_2_0 A3B3_0 A3B3_1" intLanes=":B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_8_1"/>
    <junction id=":B3_12_0" type="internal" x="89.20" y="240.80" incLanes=":B3_3_0 A3B3_0 A3B3_1 B2B3_0" intLanes=":B3_4_0 :B3_8_0 :B3_8_1"/>
    <junction id=":B3_13_0" type="internal" x="70.80" y="239.20" incLanes=":B3_10_0 B2B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_5_0"/>
    <junction id=":C0_11_0" type="internal" x="169.20" y="0.80" incLanes=":C0_6_0 B0C0_0 B0C0_1 C1C0_1" intLanes=":C0_1_0 :C0_7_0 :C0_7_1"/>
    <junction id=":C0_12_0" type="internal" x="154.56" y="-0.89" incLanes=":C0_9_0 D0C0_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C0_13_0" type="internal" x="150.80" y="-0.80" incLanes=":C0_10_0 C1C0_0 D0C0_0 D0C0_1" intLanes=":C0_0_0 :C0_4_0 :C0_4_1"/>
    <junction id=":C1_20_0" type="internal" x="159.11" y="85.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_16_0 :C1_16_1 :C1_18_0"/>
    <junction id=":C1_21_0" type="internal" x="159.20" y="89.20" incLanes=":C1_4_0 B1C1_1 C0C1_0 C0C1_1 D1C1_0" intLanes=":C1_5_0 :C1_11_0 :C1_11_1 :C1_18_0"/>
    <junction id=":C1_22_0" type="internal" x="160.89" y="74.56" incLanes=":C1_13_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_23_0" type="internal" x="160.80" y="70.80" incLanes=":C1_14_0 B1C1_0 C2C1_0 C2C1_1 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_15_0"/>
    <junction id=":C2_20_0" type="internal" x="159.11" y="165.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_16_0 :C2_16_1 :C2_18_0"/>
    <junction id=":C2_21_0" type="internal" x="159.20" y="169.20" incLanes=":C2_4_0 B2C2_1 C1C2_0 C1C2_1 D2C2_0" intLanes=":C2_5_0 :C2_11_0 :C2_11_1 :C2_18_0"/>
    <junction id=":C2_22_0" type="internal" x="160.89" y="154.56" incLanes=":C2_13_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_23_0" type="internal" x="160.80" y="150.80" incLanes=":C2_14_0 B2C2_0 C3C2_0 C3C2_1 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_15_0"/>
    <junction id=":C3_11_0" type="internal" x="165.44" y="240.89" incLanes=":C3_2_0 B3C3_0 B3C3_1" intLanes=":C3_5_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_8_1"/>
    <junction id=":C3_12_0" type="internal" x="169.20" y="240.80" incLanes=":C3_3_0 B3C3_0 B3C3_1 C2C3_0" intLanes=":C3_4_0 :C3_8_0 :C3_8_1"/>
    <junction id=":C3_13_0" type="internal" x="150.80" y="239.20" incLanes=":C3_10_0 C2C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_5_0"/>
    <junction id=":D1_11_0" type="internal" x="239.20" y="89.20" incLanes=":D1_3_0 C1D1_1 D0D1_0 D0D1_1" intLanes=":D1_4_0 :D1_4_1 :D1_9_0"/>
    <junction id=":D1_12_0" type="internal" x="240.89" y="74.56" incLanes=":D1_6_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_9_0 :D1_10_0"/>
    <junction id=":D1_13_0" type="internal" x="240.80" y="70.80" incLanes=":D1_7_0 C1D1_0 D2D1_0 D2D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_8_0"/>
    <junction id=":D2_11_0" type="internal" x="239.20" y="169.20" incLanes=":D2_3_0 C2D2_1 D1D2_0 D1D2_1" intLanes=":D2_4_0 :D2_4_1 :D2_9_0"/>
    <junction id=":D2_12_0" type="internal" x="240.89" y="154.56" incLanes=":D2_6_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_9_0 :D2_10_0"/>
    <junction id=":D2_13_0" type="internal" x="240.80" y="150.80" incLanes=":D2_7_0 C2D2_0 D3D2_0 D3D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_8_0"/>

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
