<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 08:30:17 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="3"/>
        <grid.length value="200"/>
    </grid_network>

    <output>
        <output-file value="g3_flat.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
    </building_defaults>

    <tls_building>
        <tls.set value="B1"/>
    </tls_building>

    <junctions>
        <no-internal-links value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="0.00,0.00,400.00,400.00" projParameter="!"/>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="200.00" shape="1.60,3.20 1.60,192.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="200.00" shape="3.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="200.00" shape="-1.60,192.80 -1.60,3.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="200.00" shape="1.60,207.20 1.60,396.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="200.00" shape="7.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="200.00" shape="-1.60,396.80 -1.60,207.20"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="200.00" shape="3.20,398.40 192.80,398.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="200.00" shape="192.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="200.00" shape="201.60,7.20 201.60,192.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="200.00" shape="207.20,-1.60 396.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="200.00" shape="192.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="200.00" shape="198.40,192.80 198.40,7.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="200.00" shape="201.60,207.20 201.60,392.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="200.00" shape="207.20,198.40 392.80,198.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="200.00" shape="192.80,401.60 3.20,401.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="200.00" shape="198.40,392.80 198.40,207.20"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="200.00" shape="207.20,398.40 396.80,398.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="200.00" shape="396.80,1.60 207.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="200.00" shape="401.60,3.20 401.60,192.80"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="200.00" shape="392.80,201.60 207.20,201.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="200.00" shape="398.40,192.80 398.40,3.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="200.00" shape="401.60,207.20 401.60,396.80"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="200.00" shape="396.80,401.60 207.20,401.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="200.00" shape="398.40,396.80 398.40,207.20"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGggrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGggrrrrGGgg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 B0A0_0" intLanes="" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="200.00" incLanes="A2A1_0 B1A1_0 A0A1_0" intLanes="" shape="-3.20,207.20 3.20,207.20 3.64,204.98 4.20,204.20 4.98,203.64 5.98,203.31 7.20,203.20 7.20,196.80 4.98,196.36 4.20,195.80 3.64,195.02 3.31,194.02 3.20,192.80 -3.20,192.80">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="400.00" incLanes="B2A2_0 A1A2_0" intLanes="" shape="3.20,403.20 3.20,396.80 -3.20,396.80 -2.49,400.36 -1.60,401.60 -0.36,402.49 1.24,403.02">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="B0" type="priority" x="200.00" y="0.00" incLanes="B1B0_0 C0B0_0 A0B0_0" intLanes="" shape="196.80,7.20 203.20,7.20 203.64,4.98 204.20,4.20 204.98,3.64 205.98,3.31 207.20,3.20 207.20,-3.20 192.80,-3.20 192.80,3.20 195.02,3.64 195.80,4.20 196.36,4.98 196.69,5.98">
        <request index="0" response="000010000" foes="100010000"/>
        <request index="1" response="011010000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000000" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000011000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="B1" type="traffic_light" x="200.00" y="200.00" incLanes="B2B1_0 C1B1_0 B0B1_0 A1B1_0" intLanes="" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100"/>
        <request index="10" response="0000000000000011" foes="1110000001100011"/>
        <request index="11" response="0001000001000010" foes="0001000001000010"/>
        <request index="12" response="0000000000000010" foes="0000100001000010"/>
        <request index="13" response="0000011100000110" foes="0000011111000110"/>
        <request index="14" response="0000011000110110" foes="0000011000111110"/>
        <request index="15" response="0000010000100001" foes="0000010000100001"/>
    </junction>
    <junction id="B2" type="priority" x="200.00" y="400.00" incLanes="C2B2_0 B1B2_0 A2B2_0" intLanes="" shape="207.20,403.20 207.20,396.80 204.98,396.36 204.20,395.80 203.64,395.02 203.31,394.02 203.20,392.80 196.80,392.80 196.36,395.02 195.80,395.80 195.02,396.36 194.02,396.69 192.80,396.80 192.80,403.20">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="011000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="010000000" foes="010000100"/>
        <request index="4" response="010000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000000" foes="000100010"/>
        <request index="7" response="000000000" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="C0" type="priority" x="400.00" y="0.00" incLanes="C1C0_0 B0C0_0" intLanes="" shape="396.80,3.20 403.20,3.20 402.49,-0.36 401.60,-1.60 400.36,-2.49 398.76,-3.02 396.80,-3.20">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="C1" type="priority" x="400.00" y="200.00" incLanes="C2C1_0 C0C1_0 B1C1_0" intLanes="" shape="396.80,207.20 403.20,207.20 403.20,192.80 396.80,192.80 396.36,195.02 395.80,195.80 395.02,196.36 394.02,196.69 392.80,196.80 392.80,203.20 395.02,203.64 395.80,204.20 396.36,204.98 396.69,205.98">
        <request index="0" response="000000000" foes="100010000"/>
        <request index="1" response="000000000" foes="011110000"/>
        <request index="2" response="010001000" foes="010001000"/>
        <request index="3" response="000000000" foes="010000100"/>
        <request index="4" response="000000011" foes="110000011"/>
        <request index="5" response="001000010" foes="001000010"/>
        <request index="6" response="000000010" foes="000100010"/>
        <request index="7" response="000011010" foes="000011110"/>
        <request index="8" response="000010001" foes="000010001"/>
    </junction>
    <junction id="C2" type="priority" x="400.00" y="400.00" incLanes="C1C2_0 B2C2_0" intLanes="" shape="403.20,396.80 396.80,396.80 396.80,403.20 400.36,402.49 401.60,401.60 402.49,400.36 403.02,398.76">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="A0B0" to="B0A0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="l" state="o"/>
    <connection from="A1B1" to="B1A1" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="t" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to="B2A2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" tl="B1" linkIndex="10" dir="l" state="o"/>
    <connection from="B0B1" to="B1B0" fromLane="0" toLane="0" tl="B1" linkIndex="11" dir="t" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="B1B0" to="B0B1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="B1B2" to="B2B1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B1" to="B1B2" fromLane="0" toLane="0" tl="B1" linkIndex="3" dir="t" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to="B0C0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C0" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="C1B1" to="B1C1" fromLane="0" toLane="0" tl="B1" linkIndex="7" dir="t" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C2" fromLane="0" toLane="0" dir="t" state="m"/>

</net>
