<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <e1Detector id="loop_a" lane="a_1" pos="-30" freq="60" file="loop.xml"/>
    <inductionLoop id="loop_b" lane="b_0" pos="50" freq="60" file="loop.xml"/>
    <busStop id="stop_b" lane="b_0" startPos="80" endPos="100" lines="1"/>
    <tlLogic id="J1" type="actuated" programID="1" offset="0">
        <param key="max-gap" value="3"/>
        <phase duration="20" minDur="5" maxDur="40" state="GG"/>
        <phase duration="3" state="yy"/>
        <phase duration="20" state="rr"/>
    </tlLogic>
    <vType id="truck" vClass="truck" accel="1.0" decel="4" sigma="0.5" length="10" minGap="3" carFollowModel="IDM"/>
    <vehicle id="t1" type="truck" depart="3" departLane="free" departSpeed="max">
        <route edges="a b"/>
        <stop busStop="stop_b" duration="10"/>
    </vehicle>
</additional>
