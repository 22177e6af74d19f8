<?xml version="1.0" encoding="UTF-8"?>
<!-- A through stream and U-turns merging into the same lane at the middle junction of a 3x3
     netgenerate grid with signals (grid3tl.net.xml: netgenerate grid, grid.number 3,
     grid.length 100, one lane, traffic_light junctions, seed 4). The U-turns wait inside the
     junction for the through vehicles, which pass at the start of yellow when too near to stop.
     Used by tests/unit/run/junction_wait_test.cpp. -->
<routes>
    <vType id="idm" carFollowModel="IDM" accel="2.6" decel="4.5" tau="1" minGap="2.5" length="5" maxSpeed="13.89"/>
    <route id="through" edges="A1B1 B1C1"/>
    <route id="uturn" edges="C1B1 B1C1"/>
    <flow id="t" type="idm" route="through" begin="0" end="900" period="3" departSpeed="max"/>
    <flow id="u" type="idm" route="uturn" begin="3" end="900" period="7"/>
</routes>
