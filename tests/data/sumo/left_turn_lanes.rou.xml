<?xml version="1.0" encoding="UTF-8"?>
<!-- left_turn_lanes.net.xml: ab (2 lanes, 600 m) -> bc (3 lanes, 300 m: the left lane is new
     and alone leads to cn) -> cd (2 lanes) or cn (the left turn). Left-turners start in the
     right lane of ab and must cross two lanes, one on ab and one on bc. -->
<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="15" speedDev="0"/>
    <flow id="through" type="car" begin="0" end="600" vehsPerHour="3000" from="ab" to="cd" departLane="best" departSpeed="max"/>
    <flow id="left" type="car" begin="0" end="600" vehsPerHour="600" from="ab" to="cn" departLane="0" departSpeed="max"/>
</routes>
