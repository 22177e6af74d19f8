<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="30" speedDev="0"/>
    <vType id="coach" vClass="bus" accel="1.2" decel="4" sigma="0" length="12" minGap="3"/>
    <flow id="f" type="car" begin="0" period="1" number="5" end="1e15" from="a" to="b"/>
    <vehicle id="bus1" type="coach" depart="5">
        <route edges="a b"/>
        <stop lane="b_0" endPos="100" duration="20"/>
    </vehicle>
</routes>
