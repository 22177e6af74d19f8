<?xml version="1.0" encoding="UTF-8"?>
<!-- Through and turning flows over the 3x3 grids (grid3*.net.xml): B1 is a traffic light, the
     other junctions give way by priority. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="30" speedDev="0"/>
    <flow id="we" type="car" begin="0" end="600" vehsPerHour="400" from="A1B1" to="B1C1"/>
    <flow id="ew" type="car" begin="0" end="600" vehsPerHour="400" from="C1B1" to="B1A1"/>
    <flow id="sn" type="car" begin="0" end="600" vehsPerHour="300" from="B0B1" to="B1B2"/>
    <flow id="ns" type="car" begin="0" end="600" vehsPerHour="300" from="B2B1" to="B1B0"/>
    <flow id="wn" type="car" begin="0" end="600" vehsPerHour="150" from="A1B1" to="B1B2"/>
    <flow id="se" type="car" begin="0" end="600" vehsPerHour="150" from="B0B1" to="B1C1"/>
    <flow id="edge" type="car" begin="0" end="600" vehsPerHour="300" from="A0A1" to="A1A2"/>
    <flow id="side" type="car" begin="0" end="600" vehsPerHour="300" from="B2A2" to="A2A1"/>
</routes>
