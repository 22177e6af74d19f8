"""Writes cross.rou.xml, the demand of this example: each second a vehicle enters from the west
and from the east with probability 1/10, from the north with 1/30, for an hour (seed 42), all
going straight across. Run it to remake the committed file."""
import random

rng = random.Random(42)
lines = ['<routes>',
         '    <vType id="car" accel="2.6" decel="4.5" sigma="0.5" length="5" minGap="2.5" maxSpeed="16.67"/>',
         '    <route id="WE" edges="W2C C2E"/>', '    <route id="EW" edges="E2C C2W"/>',
         '    <route id="NS" edges="N2C C2S"/>']
n = 0
for t in range(3600):
    for route, p in (("WE", 1 / 10), ("EW", 1 / 10), ("NS", 1 / 30)):
        if rng.random() < p:
            lines.append(f'    <vehicle id="{route}.{n}" type="car" route="{route}" depart="{t}" departSpeed="max"/>')
            n += 1
lines.append('</routes>')
with open("cross.rou.xml", "w") as f:
    f.write("\n".join(lines) + "\n")
