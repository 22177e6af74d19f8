<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 18:53:40 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="cross.nod.xml"/>
        <edge-files value="cross.edg.xml"/>
    </input>

    <output>
        <output-file value="cross.net.xml"/>
    </output>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="500.00,500.00" convBoundary="0.00,0.00,1000.00,1000.00" origBoundary="-500.00,-500.00,500.00,500.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.51" length="9.03" shape="498.40,507.20 498.05,504.75 497.00,503.00 495.25,501.95 492.80,501.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="14.40" shape="498.40,507.20 498.40,492.80"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="8.00" length="4.07" shape="498.40,507.20 498.95,503.35 499.04,503.20"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" speed="8.00" length="10.13" shape="499.04,503.20 500.60,500.60 503.35,498.95 507.20,498.40"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="6.51" length="9.03" shape="507.20,501.60 504.75,501.95 503.00,503.00 501.95,504.75 501.60,507.20"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="13.89" length="14.40" shape="507.20,501.60 492.80,501.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="8.00" length="4.07" shape="507.20,501.60 503.35,501.05 503.20,500.96"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" speed="8.00" length="10.13" shape="503.20,500.96 500.60,499.40 498.95,496.65 498.40,492.80"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="6.51" length="9.03" shape="501.60,492.80 501.95,495.25 503.00,497.00 504.75,498.05 507.20,498.40"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" speed="13.89" length="14.40" shape="501.60,492.80 501.60,507.20"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" speed="8.00" length="4.07" shape="501.60,492.80 501.05,496.65 500.96,496.80"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" speed="8.00" length="10.13" shape="500.96,496.80 499.40,499.40 496.65,501.05 492.80,501.60"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" speed="6.51" length="9.03" shape="492.80,498.40 495.25,498.05 497.00,497.00 498.05,495.25 498.40,492.80"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" speed="13.89" length="14.40" shape="492.80,498.40 507.20,498.40"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" speed="8.00" length="4.07" shape="492.80,498.40 496.65,498.95 496.80,499.04"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" speed="8.00" length="10.13" shape="496.80,499.04 499.40,500.60 501.05,503.35 501.60,507.20"/>
    </edge>

    <edge id="C2E" from="C" to="E" priority="-1">
        <lane id="C2E_0" index="0" speed="13.89" length="492.80" shape="507.20,498.40 1000.00,498.40"/>
    </edge>
    <edge id="C2N" from="C" to="N" priority="-1">
        <lane id="C2N_0" index="0" speed="13.89" length="492.80" shape="501.60,507.20 501.60,1000.00"/>
    </edge>
    <edge id="C2S" from="C" to="S" priority="-1">
        <lane id="C2S_0" index="0" speed="13.89" length="492.80" shape="498.40,492.80 498.40,0.00"/>
    </edge>
    <edge id="C2W" from="C" to="W" priority="-1">
        <lane id="C2W_0" index="0" speed="13.89" length="492.80" shape="492.80,501.60 0.00,501.60"/>
    </edge>
    <edge id="E2C" from="E" to="C" priority="-1">
        <lane id="E2C_0" index="0" speed="13.89" length="492.80" shape="1000.00,501.60 507.20,501.60"/>
    </edge>
    <edge id="N2C" from="N" to="C" priority="-1">
        <lane id="N2C_0" index="0" speed="13.89" length="492.80" shape="498.40,1000.00 498.40,507.20"/>
    </edge>
    <edge id="S2C" from="S" to="C" priority="-1">
        <lane id="S2C_0" index="0" speed="13.89" length="492.80" shape="501.60,0.00 501.60,492.80"/>
    </edge>
    <edge id="W2C" from="W" to="C" priority="-1">
        <lane id="W2C_0" index="0" speed="13.89" length="492.80" shape="0.00,498.40 492.80,498.40"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="500.00" y="500.00" incLanes="N2C_0 E2C_0 S2C_0 W2C_0" intLanes=":C_0_0 :C_1_0 :C_12_0 :C_3_0 :C_4_0 :C_13_0 :C_6_0 :C_7_0 :C_14_0 :C_9_0 :C_10_0 :C_15_0" shape="496.80,507.20 503.20,507.20 503.64,504.98 504.20,504.20 504.98,503.64 505.98,503.31 507.20,503.20 507.20,496.80 504.98,496.36 504.20,495.80 503.64,495.02 503.31,494.02 503.20,492.80 496.80,492.80 496.36,495.02 495.80,495.80 495.02,496.36 494.02,496.69 492.80,496.80 492.80,503.20 495.02,503.64 495.80,504.20 496.36,504.98 496.69,505.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="E" type="dead_end" x="1000.00" y="500.00" incLanes="C2E_0" intLanes="" shape="1000.00,500.00 1000.00,496.80 1000.00,500.00"/>
    <junction id="N" type="dead_end" x="500.00" y="1000.00" incLanes="C2N_0" intLanes="" shape="500.00,1000.00 503.20,1000.00 500.00,1000.00"/>
    <junction id="S" type="dead_end" x="500.00" y="0.00" incLanes="C2S_0" intLanes="" shape="500.00,0.00 496.80,0.00 500.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="500.00" incLanes="C2W_0" intLanes="" shape="0.00,500.00 0.00,503.20 0.00,500.00"/>

    <junction id=":C_12_0" type="internal" x="499.04" y="503.20" incLanes=":C_2_0 S2C_0" intLanes=":C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_10_0 :C_11_0"/>
    <junction id=":C_13_0" type="internal" x="503.20" y="500.96" incLanes=":C_5_0 W2C_0" intLanes=":C_1_0 :C_2_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0"/>
    <junction id=":C_14_0" type="internal" x="500.96" y="496.80" incLanes=":C_8_0 N2C_0" intLanes=":C_0_0 :C_1_0 :C_4_0 :C_5_0 :C_10_0 :C_11_0"/>
    <junction id=":C_15_0" type="internal" x="496.80" y="499.04" incLanes=":C_11_0 E2C_0" intLanes=":C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_7_0 :C_8_0"/>

    <connection from="E2C" to="C2N" fromLane="0" toLane="0" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="E2C" to="C2W" fromLane="0" toLane="0" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="E2C" to="C2S" fromLane="0" toLane="0" via=":C_5_0" tl="C" linkIndex="5" dir="l" state="o"/>
    <connection from="N2C" to="C2W" fromLane="0" toLane="0" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="O"/>
    <connection from="N2C" to="C2S" fromLane="0" toLane="0" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="O"/>
    <connection from="N2C" to="C2E" fromLane="0" toLane="0" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="S2C" to="C2E" fromLane="0" toLane="0" via=":C_6_0" tl="C" linkIndex="6" dir="r" state="O"/>
    <connection from="S2C" to="C2N" fromLane="0" toLane="0" via=":C_7_0" tl="C" linkIndex="7" dir="s" state="O"/>
    <connection from="S2C" to="C2W" fromLane="0" toLane="0" via=":C_8_0" tl="C" linkIndex="8" dir="l" state="o"/>
    <connection from="W2C" to="C2S" fromLane="0" toLane="0" via=":C_9_0" tl="C" linkIndex="9" dir="r" state="o"/>
    <connection from="W2C" to="C2E" fromLane="0" toLane="0" via=":C_10_0" tl="C" linkIndex="10" dir="s" state="o"/>
    <connection from="W2C" to="C2N" fromLane="0" toLane="0" via=":C_11_0" tl="C" linkIndex="11" dir="l" state="o"/>

    <connection from=":C_0" to="C2W" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="C2S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="C2E" fromLane="0" toLane="0" via=":C_12_0" dir="l" state="m"/>
    <connection from=":C_12" to="C2E" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_3" to="C2N" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_4" to="C2W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_5" to="C2S" fromLane="0" toLane="0" via=":C_13_0" dir="l" state="m"/>
    <connection from=":C_13" to="C2S" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_6" to="C2E" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_7" to="C2N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_8" to="C2W" fromLane="0" toLane="0" via=":C_14_0" dir="l" state="m"/>
    <connection from=":C_14" to="C2W" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_9" to="C2S" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_10" to="C2E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_11" to="C2N" fromLane="0" toLane="0" via=":C_15_0" dir="l" state="m"/>
    <connection from=":C_15" to="C2N" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
