<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 05:47:13 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lc.nod.xml"/>
        <edge-files value="lc.edg.xml"/>
        <connection-files value="lc.con.xml"/>
    </input>

    <output>
        <output-file value="lc.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.limit-turn-speed value="-1"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1300.00,400.00" origBoundary="0.00,0.00,1300.00,400.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="15.00" length="8.81" shape="596.00,-4.80 598.46,-5.30 600.00,-6.40 601.54,-7.50 604.00,-8.00"/>
        <lane id=":b_0_1" index="1" speed="15.00" length="8.81" shape="596.00,-1.60 598.46,-2.10 600.00,-3.20 601.54,-4.30 604.00,-4.80"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="15.00" length="11.79" shape="896.00,-8.00 899.39,-7.50 901.60,-6.40 903.81,-5.30 907.20,-4.80"/>
        <lane id=":c_0_1" index="1" speed="15.00" length="11.79" shape="896.00,-4.80 899.39,-4.30 901.60,-3.20 903.81,-2.10 907.20,-1.60"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" speed="15.00" length="9.03" shape="896.00,-1.60 898.45,-1.25 900.20,-0.20 901.25,1.55 901.60,4.00"/>
    </edge>

    <edge id="ab" from="a" to="b" priority="-1">
        <lane id="ab_0" index="0" speed="15.00" length="596.00" shape="0.00,-4.80 596.00,-4.80"/>
        <lane id="ab_1" index="1" speed="15.00" length="596.00" shape="0.00,-1.60 596.00,-1.60"/>
    </edge>
    <edge id="bc" from="b" to="c" priority="-1">
        <lane id="bc_0" index="0" speed="15.00" length="292.00" shape="604.00,-8.00 896.00,-8.00"/>
        <lane id="bc_1" index="1" speed="15.00" length="292.00" shape="604.00,-4.80 896.00,-4.80"/>
        <lane id="bc_2" index="2" speed="15.00" length="292.00" shape="604.00,-1.60 896.00,-1.60"/>
    </edge>
    <edge id="cd" from="c" to="d" priority="-1">
        <lane id="cd_0" index="0" speed="15.00" length="392.80" shape="907.20,-4.80 1300.00,-4.80"/>
        <lane id="cd_1" index="1" speed="15.00" length="392.80" shape="907.20,-1.60 1300.00,-1.60"/>
    </edge>
    <edge id="cn" from="c" to="n" priority="-1">
        <lane id="cn_0" index="0" speed="15.00" length="396.00" shape="901.60,4.00 901.60,400.00"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="b" type="priority" x="600.00" y="0.00" incLanes="ab_0 ab_1" intLanes=":b_0_0 :b_0_1" shape="604.00,0.00 604.00,-9.60 600.97,-8.77 599.03,-7.23 597.79,-6.64 596.00,-6.40 596.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="900.00" y="0.00" incLanes="bc_0 bc_1 bc_2" intLanes=":c_0_0 :c_0_1 :c_2_0" shape="900.00,4.00 903.20,4.00 903.64,1.78 904.20,1.00 904.98,0.44 905.98,0.11 907.20,0.00 907.20,-6.40 904.75,-6.64 903.00,-7.23 900.20,-8.77 898.45,-9.36 896.00,-9.60 896.00,0.00 898.22,0.44 899.00,1.00 899.56,1.78 899.89,2.78">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="d" type="dead_end" x="1300.00" y="0.00" incLanes="cd_0 cd_1" intLanes="" shape="1300.00,-6.40 1300.00,0.00"/>
    <junction id="n" type="dead_end" x="900.00" y="400.00" incLanes="cn_0" intLanes="" shape="903.20,400.00 900.00,400.00"/>

    <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>
    <connection from="ab" to="bc" fromLane="1" toLane="1" via=":b_0_1" dir="s" state="M"/>
    <connection from="bc" to="cd" fromLane="0" toLane="0" via=":c_0_0" dir="s" state="M"/>
    <connection from="bc" to="cd" fromLane="1" toLane="1" via=":c_0_1" dir="s" state="M"/>
    <connection from="bc" to="cn" fromLane="2" toLane="0" via=":c_2_0" dir="l" state="M"/>

    <connection from=":b_0" to="bc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_0" to="bc" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_0" to="cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_0" to="cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_2" to="cn" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
