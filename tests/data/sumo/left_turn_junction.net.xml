<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 17:22:13 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="left_turn_junction.nod.xml"/>
        <edge-files value="left_turn_junction.edg.xml"/>
    </input>

    <output>
        <output-file value="left_turn_junction.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="400.00,400.00" convBoundary="0.00,0.00,400.00,800.00" origBoundary="-400.00,-400.00,0.00,400.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" speed="6.51" length="9.03" shape="398.40,407.20 398.05,404.75 397.00,403.00 395.25,401.95 392.80,401.60"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" speed="13.89" length="14.40" shape="398.40,407.20 398.40,392.80"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" speed="13.89" length="14.40" shape="401.60,392.80 401.60,407.20"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" speed="8.00" length="4.07" shape="401.60,392.80 401.05,396.65 400.96,396.80"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" speed="8.00" length="10.13" shape="400.96,396.80 399.40,399.40 396.65,401.05 392.80,401.60"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" speed="6.51" length="9.03" shape="392.80,398.40 395.25,398.05 397.00,397.00 398.05,395.25 398.40,392.80"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" speed="8.00" length="14.19" shape="392.80,398.40 396.65,398.95 399.40,400.60 401.05,403.35 401.60,407.20"/>
    </edge>

    <edge id="cn" from="C" to="N" priority="2">
        <lane id="cn_0" index="0" speed="13.89" length="392.80" shape="401.60,407.20 401.60,800.00"/>
    </edge>
    <edge id="cs" from="C" to="S" priority="2">
        <lane id="cs_0" index="0" speed="13.89" length="392.80" shape="398.40,392.80 398.40,0.00"/>
    </edge>
    <edge id="cw" from="C" to="W" priority="1">
        <lane id="cw_0" index="0" speed="13.89" length="392.80" shape="392.80,401.60 0.00,401.60"/>
    </edge>
    <edge id="nc" from="N" to="C" priority="2">
        <lane id="nc_0" index="0" speed="13.89" length="392.80" shape="398.40,800.00 398.40,407.20"/>
    </edge>
    <edge id="sc" from="S" to="C" priority="2">
        <lane id="sc_0" index="0" speed="13.89" length="392.80" shape="401.60,0.00 401.60,392.80"/>
    </edge>
    <edge id="wc" from="W" to="C" priority="1">
        <lane id="wc_0" index="0" speed="13.89" length="392.80" shape="0.00,398.40 392.80,398.40"/>
    </edge>

    <junction id="C" type="priority" x="400.00" y="400.00" incLanes="nc_0 sc_0 wc_0" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_6_0 :C_4_0 :C_5_0" shape="396.80,407.20 403.20,407.20 403.20,392.80 396.80,392.80 396.36,395.02 395.80,395.80 395.02,396.36 394.02,396.69 392.80,396.80 392.80,403.20 395.02,403.64 395.80,404.20 396.36,404.98 396.69,405.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="N" type="dead_end" x="400.00" y="800.00" incLanes="cn_0" intLanes="" shape="400.00,800.00 403.20,800.00 400.00,800.00"/>
    <junction id="S" type="dead_end" x="400.00" y="0.00" incLanes="cs_0" intLanes="" shape="400.00,0.00 396.80,0.00 400.00,0.00"/>
    <junction id="W" type="dead_end" x="0.00" y="400.00" incLanes="cw_0" intLanes="" shape="0.00,400.00 0.00,403.20 0.00,400.00"/>

    <junction id=":C_6_0" type="internal" x="400.96" y="396.80" incLanes=":C_3_0 nc_0" intLanes=":C_0_0 :C_1_0 :C_5_0"/>

    <connection from="nc" to="cw" fromLane="0" toLane="0" via=":C_0_0" dir="r" state="M"/>
    <connection from="nc" to="cs" fromLane="0" toLane="0" via=":C_1_0" dir="s" state="M"/>
    <connection from="sc" to="cn" fromLane="0" toLane="0" via=":C_2_0" dir="s" state="M"/>
    <connection from="sc" to="cw" fromLane="0" toLane="0" via=":C_3_0" dir="l" state="m"/>
    <connection from="wc" to="cs" fromLane="0" toLane="0" via=":C_4_0" dir="r" state="m"/>
    <connection from="wc" to="cn" fromLane="0" toLane="0" via=":C_5_0" dir="l" state="m"/>

    <connection from=":C_0" to="cw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_1" to="cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_2" to="cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_3" to="cw" fromLane="0" toLane="0" via=":C_6_0" dir="l" state="m"/>
    <connection from=":C_6" to="cw" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C_4" to="cs" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C_5" to="cn" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
