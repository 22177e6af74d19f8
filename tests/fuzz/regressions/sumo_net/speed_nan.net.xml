<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-edge road through one signal (tests/unit/exp/sumo_scenario_test.cpp): edge a has a
     bus lane on the right; the signal is green 0-30 s and red 30-60 s of each minute. -->
<net version="1.9">
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="13.89" length="5.00" shape="200.00,-4.80 205.00,-1.60"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" speed="13.89" length="5.00" shape="200.00,-1.60 205.00,-1.60"/>
    </edge>
    <edge id="a" from="J0" to="J1" priority="1">
        <lane id="a_0" index="0" allow="bus" speed="13.89" length="200.00" shape="0.00,-4.80 200.00,-4.80"/>
        <lane id="a_1" index="1" speed="nan" length="200.00" shape="0.00,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="b" from="J1" to="J2" priority="1">
        <lane id="b_0" index="0" speed="13.89" length="300.00" shape="205.00,-1.60 505.00,-1.60"/>
    </edge>
    <tlLogic id="J1" type="static" programID="0" offset="0">
        <phase duration="30" state="GG"/>
        <phase duration="30" state="rr"/>
    </tlLogic>
    <junction id="J0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes=""/>
    <junction id="J1" type="traffic_light" x="202.50" y="0.00" incLanes="a_0 a_1" intLanes=":J1_0_0 :J1_1_0">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="J2" type="dead_end" x="505.00" y="0.00" incLanes="b_0" intLanes=""/>
    <connection from="a" to="b" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="s" state="O"/>
    <connection from="a" to="b" fromLane="1" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="O"/>
    <connection from=":J1_0" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="b" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
