<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16 09:10:44 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="2"/>
        <spider.space-radius value="100"/>
    </spider_network>

    <output>
        <output-file value="sp.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
    </building_defaults>

    <random_number>
        <seed value="2"/>
    </random_number>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="200.00,200.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="-200.00,-200.00,200.00,200.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="198.40,207.20 198.05,204.75 197.00,203.00 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="7.80" length="13.44" shape="198.40,207.20 199.19,204.07 201.24,201.24 204.07,199.19 207.20,198.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="4.67" shape="198.40,207.20 199.20,206.00 200.00,205.60 200.80,206.00 201.60,207.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="207.20,201.60 204.75,201.95 203.00,203.00 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="7.80" length="13.44" shape="207.20,201.60 204.07,200.81 201.24,198.76 199.19,195.93 198.40,192.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="3.65" length="4.67" shape="207.20,201.60 206.00,200.80 205.60,200.00 206.00,199.20 207.20,198.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="201.60,192.80 201.95,195.25 203.00,197.00 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="7.80" length="13.44" shape="201.60,192.80 200.81,195.93 198.76,198.76 195.93,200.81 192.80,201.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="4.67" shape="201.60,192.80 200.80,194.00 200.00,194.40 199.20,194.00 198.40,192.80"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="192.80,198.40 195.25,198.05 197.00,197.00 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="7.80" length="13.44" shape="192.80,198.40 195.93,199.19 198.76,201.24 200.81,204.07 201.60,207.20"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="3.65" length="4.67" shape="192.80,198.40 194.00,199.20 194.40,200.00 194.00,200.80 192.80,201.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="12.73" length="15.02" shape="305.33,201.60 302.80,202.09 299.87,203.56 296.55,206.00 292.84,209.42"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="17.05" shape="305.33,201.60 288.27,201.60"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="13.73" length="3.53" shape="305.33,201.60 302.16,201.05 301.87,200.92"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="3.65" length="1.44" shape="305.33,201.60 304.13,200.80"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.73" length="13.98" shape="301.87,200.92 298.64,199.41 294.78,196.67 290.58,192.84"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="3.65" length="3.23" shape="304.13,200.80 303.73,200.00 304.13,199.20 305.33,198.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="12.77" length="15.10" shape="292.84,190.58 295.58,193.29 298.53,195.81 301.76,197.67 305.33,198.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.73" length="21.49" shape="292.84,190.58 296.37,195.29 297.55,200.00 296.37,204.71 292.84,209.42"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="7.42" length="19.31" shape="292.84,190.58 296.69,195.40 297.21,198.84 294.41,200.91 288.27,201.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="3.65" length="4.67" shape="292.84,190.58 293.12,191.99 292.84,192.84 291.99,193.12 290.58,192.84"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="5.47" length="9.74" shape="288.27,198.40 291.37,198.05 292.78,197.01 292.52,195.27 290.58,192.84"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="17.05" shape="288.27,198.40 305.33,198.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="7.42" length="6.00" shape="288.27,198.40 294.24,199.07"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="1.44" shape="288.27,198.40 289.47,199.20"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="7.42" length="13.30" shape="294.24,199.07 294.41,199.09 297.21,201.16 296.69,204.60 292.84,209.42"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="3.23" shape="289.47,199.20 289.87,200.00 289.47,200.80 288.27,201.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="5.47" length="9.74" shape="290.58,207.16 292.52,204.73 292.78,202.99 291.37,201.95 288.27,201.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="8.54" length="16.33" shape="290.58,207.16 293.26,203.58 294.16,200.00 293.26,196.42 290.58,192.84"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="13.73" length="17.52" shape="290.58,207.16 294.78,203.33 298.64,200.59 302.16,198.95 305.33,198.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="3.65" length="4.67" shape="290.58,207.16 291.99,206.88 292.84,207.16 293.12,208.01 292.84,209.42"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="12.73" length="15.02" shape="198.40,305.33 197.91,302.80 196.44,299.87 194.00,296.55 190.58,292.84"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="17.05" shape="198.40,305.33 198.40,288.27"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="13.73" length="3.53" shape="198.40,305.33 198.95,302.16 199.08,301.87"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="3.65" length="1.44" shape="198.40,305.33 199.20,304.13"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.73" length="13.98" shape="199.08,301.87 200.59,298.64 203.33,294.78 207.16,290.58"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="3.65" length="3.23" shape="199.20,304.13 200.00,303.73 200.80,304.13 201.60,305.33"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="12.73" length="15.02" shape="209.42,292.84 206.00,296.55 203.56,299.87 202.09,302.80 201.60,305.33"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.73" length="21.49" shape="209.42,292.84 204.71,296.37 200.00,297.55 195.29,296.37 190.58,292.84"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="7.42" length="19.31" shape="209.42,292.84 204.60,296.69 201.16,297.21 199.09,294.41 198.40,288.27"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="3.65" length="4.67" shape="209.42,292.84 208.01,293.12 207.16,292.84 206.88,291.99 207.16,290.58"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="5.47" length="9.74" shape="201.60,288.27 201.95,291.37 202.99,292.78 204.73,292.52 207.16,290.58"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="17.05" shape="201.60,288.27 201.60,305.33"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="7.42" length="6.00" shape="201.60,288.27 200.93,294.24"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="3.65" length="1.44" shape="201.60,288.27 200.80,289.47"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="7.42" length="13.30" shape="200.93,294.24 200.91,294.41 198.84,297.21 195.40,296.69 190.58,292.84"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="3.23" shape="200.80,289.47 200.00,289.87 199.20,289.47 198.40,288.27"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="5.47" length="9.74" shape="192.84,290.58 195.27,292.52 197.01,292.78 198.05,291.37 198.40,288.27"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="8.54" length="16.33" shape="192.84,290.58 196.42,293.26 200.00,294.16 203.58,293.26 207.16,290.58"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="13.73" length="17.52" shape="192.84,290.58 196.67,294.78 199.41,298.64 201.05,302.16 201.60,305.33"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="3.65" length="4.67" shape="192.84,290.58 193.12,291.99 192.84,292.84 191.99,293.12 190.58,292.84"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="12.73" length="15.02" shape="107.16,209.42 103.45,206.00 100.13,203.56 97.20,202.09 94.67,201.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="9.73" length="21.49" shape="107.16,209.42 103.63,204.71 102.45,200.00 103.63,195.29 107.16,190.58"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="7.42" length="19.31" shape="107.16,209.42 103.31,204.60 102.79,201.16 105.59,199.09 111.73,198.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="3.65" length="4.67" shape="107.16,209.42 106.88,208.01 107.16,207.16 108.01,206.88 109.42,207.16"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.47" length="9.74" shape="111.73,201.60 108.63,201.95 107.22,202.99 107.48,204.73 109.42,207.16"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="17.05" shape="111.73,201.60 94.67,201.60"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="7.42" length="6.00" shape="111.73,201.60 105.76,200.93"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="3.65" length="1.44" shape="111.73,201.60 110.53,200.80"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="7.42" length="13.30" shape="105.76,200.93 105.59,200.91 102.79,198.84 103.31,195.40 107.16,190.58"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="3.65" length="3.23" shape="110.53,200.80 110.13,200.00 110.53,199.20 111.73,198.40"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="5.47" length="9.74" shape="109.42,192.84 107.48,195.27 107.22,197.01 108.63,198.05 111.73,198.40"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="8.54" length="16.33" shape="109.42,192.84 106.74,196.42 105.84,200.00 106.74,203.58 109.42,207.16"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.73" length="17.52" shape="109.42,192.84 105.22,196.67 101.36,199.41 97.84,201.05 94.67,201.60"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="3.65" length="4.67" shape="109.42,192.84 108.01,193.12 107.16,192.84 106.88,191.99 107.16,190.58"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="12.77" length="15.10" shape="94.67,198.40 98.24,197.67 101.47,195.81 104.42,193.29 107.16,190.58"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="17.05" shape="94.67,198.40 111.73,198.40"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="13.73" length="3.53" shape="94.67,198.40 97.84,198.95 98.13,199.08"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="3.65" length="1.44" shape="94.67,198.40 95.87,199.20"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="13.73" length="13.98" shape="98.13,199.08 101.36,200.59 105.22,203.33 109.42,207.16"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="3.65" length="3.23" shape="95.87,199.20 96.27,200.00 95.87,200.80 94.67,201.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="5.47" length="9.74" shape="198.40,111.73 198.05,108.63 197.01,107.22 195.27,107.48 192.84,109.42"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="17.05" shape="198.40,111.73 198.40,94.67"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="7.42" length="6.00" shape="198.40,111.73 199.07,105.76"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="3.65" length="1.44" shape="198.40,111.73 199.20,110.53"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="7.42" length="13.30" shape="199.07,105.76 199.09,105.59 201.16,102.79 204.60,103.31 209.42,107.16"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="3.65" length="3.23" shape="199.20,110.53 200.00,110.13 200.80,110.53 201.60,111.73"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.47" length="9.74" shape="207.16,109.42 204.73,107.48 202.99,107.22 201.95,108.63 201.60,111.73"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.54" length="16.33" shape="207.16,109.42 203.58,106.74 200.00,105.84 196.42,106.74 192.84,109.42"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.73" length="17.52" shape="207.16,109.42 203.33,105.22 200.59,101.36 198.95,97.84 198.40,94.67"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="3.65" length="4.67" shape="207.16,109.42 206.88,108.01 207.16,107.16 208.01,106.88 209.42,107.16"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="12.73" length="15.02" shape="201.60,94.67 202.09,97.20 203.56,100.13 206.00,103.45 209.42,107.16"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="17.05" shape="201.60,94.67 201.60,111.73"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.73" length="3.53" shape="201.60,94.67 201.05,97.84 200.92,98.13"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="3.65" length="1.44" shape="201.60,94.67 200.80,95.87"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="13.73" length="13.98" shape="200.92,98.13 199.41,101.36 196.67,105.22 192.84,109.42"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="3.65" length="3.23" shape="200.80,95.87 200.00,96.27 199.20,95.87 198.40,94.67"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="12.77" length="15.10" shape="190.58,107.16 193.29,104.42 195.81,101.47 197.67,98.24 198.40,94.67"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="9.73" length="21.49" shape="190.58,107.16 195.29,103.63 200.00,102.45 204.71,103.63 209.42,107.16"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="7.42" length="19.31" shape="190.58,107.16 195.40,103.31 198.84,102.79 200.91,105.59 201.60,111.73"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="3.65" length="4.67" shape="190.58,107.16 191.99,106.88 192.84,107.16 193.12,108.01 192.84,109.42"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="9.73" length="21.49" shape="392.84,190.58 396.37,195.29 397.55,200.00 396.37,204.71 392.84,209.42"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="7.42" length="9.49" shape="392.84,190.58 396.69,195.40 397.19,198.68"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="3.65" length="1.44" shape="392.84,190.58 393.12,191.99"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="7.42" length="9.82" shape="397.19,198.68 397.21,198.84 394.41,200.91 388.27,201.60"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="3.65" length="3.23" shape="393.12,191.99 392.84,192.84 391.99,193.12 390.58,192.84"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="5.47" length="9.74" shape="388.27,198.40 391.37,198.05 392.78,197.01 392.52,195.27 390.58,192.84"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="7.42" length="19.31" shape="388.27,198.40 394.41,199.09 397.21,201.16 396.69,204.60 392.84,209.42"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="3.65" length="4.67" shape="388.27,198.40 389.47,199.20 389.87,200.00 389.47,200.80 388.27,201.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="5.47" length="9.74" shape="390.58,207.16 392.52,204.73 392.78,202.99 391.37,201.95 388.27,201.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="8.54" length="16.33" shape="390.58,207.16 393.26,203.58 394.16,200.00 393.26,196.42 390.58,192.84"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="3.65" length="1.30" shape="390.58,207.16 391.86,206.90"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="3.65" length="3.37" shape="391.86,206.90 391.99,206.88 392.84,207.16 393.12,208.01 392.84,209.42"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="9.73" length="21.49" shape="209.42,392.84 204.71,396.37 200.00,397.55 195.29,396.37 190.58,392.84"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="7.42" length="9.49" shape="209.42,392.84 204.60,396.69 201.32,397.19"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="3.65" length="1.44" shape="209.42,392.84 208.01,393.12"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="7.42" length="9.82" shape="201.32,397.19 201.16,397.21 199.09,394.41 198.40,388.27"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="3.65" length="3.23" shape="208.01,393.12 207.16,392.84 206.88,391.99 207.16,390.58"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="5.47" length="9.74" shape="201.60,388.27 201.95,391.37 202.99,392.78 204.73,392.52 207.16,390.58"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="7.42" length="19.31" shape="201.60,388.27 200.91,394.41 198.84,397.21 195.40,396.69 190.58,392.84"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="3.65" length="4.67" shape="201.60,388.27 200.80,389.47 200.00,389.87 199.20,389.47 198.40,388.27"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="5.47" length="9.74" shape="192.84,390.58 195.27,392.52 197.01,392.78 198.05,391.37 198.40,388.27"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="8.54" length="16.33" shape="192.84,390.58 196.42,393.26 200.00,394.16 203.58,393.26 207.16,390.58"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="3.65" length="1.30" shape="192.84,390.58 193.10,391.86"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="3.65" length="3.37" shape="193.10,391.86 193.12,391.99 192.84,392.84 191.99,393.12 190.58,392.84"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="9.73" length="21.49" shape="7.16,209.42 3.63,204.71 2.45,200.00 3.63,195.29 7.16,190.58"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="7.42" length="9.49" shape="7.16,209.42 3.31,204.60 2.81,201.32"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="3.65" length="1.44" shape="7.16,209.42 6.88,208.01"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="7.42" length="9.82" shape="2.81,201.32 2.79,201.16 5.59,199.09 11.73,198.40"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="3.65" length="3.23" shape="6.88,208.01 7.16,207.16 8.01,206.88 9.42,207.16"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.47" length="9.74" shape="11.73,201.60 8.63,201.95 7.22,202.99 7.48,204.73 9.42,207.16"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="7.42" length="19.31" shape="11.73,201.60 5.59,200.91 2.79,198.84 3.31,195.40 7.16,190.58"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="3.65" length="4.67" shape="11.73,201.60 10.53,200.80 10.13,200.00 10.53,199.20 11.73,198.40"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="5.47" length="9.74" shape="9.42,192.84 7.48,195.27 7.22,197.01 8.63,198.05 11.73,198.40"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="8.54" length="16.33" shape="9.42,192.84 6.74,196.42 5.84,200.00 6.74,203.58 9.42,207.16"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="3.65" length="1.30" shape="9.42,192.84 8.14,193.10"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="3.65" length="3.37" shape="8.14,193.10 8.01,193.12 7.16,192.84 6.88,191.99 7.16,190.58"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="5.47" length="9.74" shape="198.40,11.73 198.05,8.63 197.01,7.22 195.27,7.48 192.84,9.42"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="7.42" length="19.31" shape="198.40,11.73 199.09,5.59 201.16,2.79 204.60,3.31 209.42,7.16"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="3.65" length="4.67" shape="198.40,11.73 199.20,10.53 200.00,10.13 200.80,10.53 201.60,11.73"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.47" length="9.74" shape="207.16,9.42 204.73,7.48 202.99,7.22 201.95,8.63 201.60,11.73"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="8.54" length="16.33" shape="207.16,9.42 203.58,6.74 200.00,5.84 196.42,6.74 192.84,9.42"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="3.65" length="1.30" shape="207.16,9.42 206.90,8.14"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="3.65" length="3.37" shape="206.90,8.14 206.88,8.01 207.16,7.16 208.01,6.88 209.42,7.16"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="9.73" length="21.49" shape="190.58,7.16 195.29,3.63 200.00,2.45 204.71,3.63 209.42,7.16"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="7.42" length="9.49" shape="190.58,7.16 195.40,3.31 198.68,2.81"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="3.65" length="1.44" shape="190.58,7.16 191.99,6.88"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="7.42" length="9.82" shape="198.68,2.81 198.84,2.79 200.91,5.59 201.60,11.73"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="3.65" length="3.23" shape="191.99,6.88 192.84,7.16 193.12,8.01 192.84,9.42"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="81.07" shape="207.20,198.40 288.27,198.40"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="81.07" shape="201.60,207.20 201.60,288.27"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="81.07" shape="192.80,201.60 111.73,201.60"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="81.07" shape="198.40,192.80 198.40,111.73"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="81.07" shape="288.27,201.60 207.20,201.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="117.97" shape="292.84,209.42 209.42,292.84"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" speed="13.89" length="117.97" shape="290.58,192.84 207.16,109.42"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="82.95" shape="305.33,198.40 388.27,198.40"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="81.07" shape="198.40,288.27 198.40,207.20"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="117.97" shape="207.16,290.58 290.58,207.16"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="117.97" shape="190.58,292.84 107.16,209.42"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="82.95" shape="201.60,305.33 201.60,388.27"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="81.07" shape="111.73,198.40 192.80,198.40"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="117.97" shape="109.42,207.16 192.84,290.58"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="117.97" shape="107.16,190.58 190.58,107.16"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="82.95" shape="94.67,201.60 11.73,201.60"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="81.07" shape="201.60,111.73 201.60,192.80"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" speed="13.89" length="117.97" shape="209.42,107.16 292.84,190.58"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="117.97" shape="192.84,109.42 109.42,192.84"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="82.95" shape="198.40,94.67 198.40,11.73"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="82.95" shape="388.27,201.60 305.33,201.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="259.39" shape="392.84,209.42 209.42,392.84"/>
    </edge>
    <edge id="C1C4" from="C1" to="C4" priority="-1">
        <lane id="C1C4_0" index="0" speed="13.89" length="259.39" shape="390.58,192.84 207.16,9.42"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="82.95" shape="198.40,388.27 198.40,305.33"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="259.39" shape="207.16,390.58 390.58,207.16"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="259.39" shape="190.58,392.84 7.16,209.42"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="82.95" shape="11.73,198.40 94.67,198.40"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="259.39" shape="9.42,207.16 192.84,390.58"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="259.39" shape="7.16,190.58 190.58,7.16"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="82.95" shape="201.60,11.73 201.60,94.67"/>
    </edge>
    <edge id="C4C1" from="C4" to="C1" priority="-1">
        <lane id="C4C1_0" index="0" speed="13.89" length="259.39" shape="209.42,7.16 392.84,190.58"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="259.39" shape="192.84,9.42 9.42,192.84"/>
    </edge>

    <junction id="A1" type="unregulated" x="200.00" y="200.00" incLanes="B2A1_0 B1A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98"/>
    <junction id="B1" type="priority" x="300.00" y="200.00" incLanes="C1B1_0 B4B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_16_0 :B1_17_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_18_0 :B1_19_0 :B1_12_0 :B1_13_0 :B1_14_0 :B1_15_0" shape="305.33,203.20 305.33,196.80 302.29,195.98 300.49,194.96 298.50,193.53 296.33,191.69 293.97,189.45 289.45,193.97 290.57,195.54 290.57,196.09 290.18,196.49 289.42,196.72 288.27,196.80 288.27,203.20 290.18,203.51 290.57,203.91 290.57,204.46 290.20,205.16 289.45,206.03 293.97,210.55 296.33,208.31 298.50,206.47 300.49,205.04 302.29,204.02 303.90,203.40">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="200.00" y="300.00" incLanes="C2B2_0 B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_16_0 :B2_17_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_18_0 :B2_19_0 :B2_12_0 :B2_13_0 :B2_14_0 :B2_15_0" shape="196.80,305.33 203.20,305.33 204.02,302.29 205.04,300.49 206.47,298.50 208.31,296.33 210.55,293.97 206.03,289.45 204.46,290.57 203.91,290.57 203.51,290.18 203.28,289.42 203.20,288.27 196.80,288.27 196.49,290.18 196.09,290.57 195.54,290.57 194.84,290.20 193.97,289.45 189.45,293.97 191.69,296.33 193.53,298.50 194.96,300.49 195.98,302.29 196.60,303.90">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="100.00" y="200.00" incLanes="B2B3_0 A1B3_0 B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_16_0 :B3_17_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0 :B3_18_0 :B3_19_0" shape="106.03,210.55 110.55,206.03 109.43,204.46 109.43,203.91 109.82,203.51 110.58,203.28 111.73,203.20 111.73,196.80 109.82,196.49 109.43,196.09 109.43,195.54 109.80,194.84 110.55,193.97 106.03,189.45 103.67,191.69 101.50,193.53 99.51,194.96 97.71,195.98 96.10,196.60 94.67,196.80 94.67,203.20 97.71,204.02 99.51,205.04 101.50,206.47 103.67,208.31">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="B4" type="priority" x="200.00" y="100.00" incLanes="A1B4_0 B1B4_0 C4B4_0 B3B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_16_0 :B4_17_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_18_0 :B4_19_0 :B4_12_0 :B4_13_0 :B4_14_0 :B4_15_0" shape="196.80,111.73 203.20,111.73 203.51,109.82 203.91,109.43 204.46,109.43 205.16,109.80 206.03,110.55 210.55,106.03 208.31,103.67 206.47,101.50 205.04,99.51 204.02,97.71 203.40,96.10 203.20,94.67 196.80,94.67 195.98,97.71 194.96,99.51 193.53,101.50 191.69,103.67 189.45,106.03 193.97,110.55 195.54,109.43 196.09,109.43 196.49,109.82 196.72,110.58">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="400.00" y="200.00" incLanes="C4C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_9_0 :C1_10_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_11_0" shape="393.97,189.45 389.45,193.97 390.57,195.54 390.57,196.09 390.18,196.49 389.42,196.72 388.27,196.80 388.27,203.20 390.18,203.51 390.57,203.91 390.57,204.46 390.20,205.16 389.45,206.03 393.97,210.55 396.90,207.04 398.66,203.52 399.25,200.00 398.66,196.48 396.90,192.96">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="C2" type="priority" x="200.00" y="400.00" incLanes="C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_9_0 :C2_10_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_11_0" shape="210.55,393.97 206.03,389.45 204.46,390.57 203.91,390.57 203.51,390.18 203.28,389.42 203.20,388.27 196.80,388.27 196.49,390.18 196.09,390.57 195.54,390.57 194.84,390.20 193.97,389.45 189.45,393.97 192.96,396.90 196.48,398.66 200.00,399.25 203.52,398.66 207.04,396.90">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="C3" type="priority" x="0.00" y="200.00" incLanes="C2C3_0 B3C3_0 C4C3_0" intLanes=":C3_0_0 :C3_9_0 :C3_10_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_11_0" shape="6.03,210.55 10.55,206.03 9.43,204.46 9.43,203.91 9.82,203.51 10.58,203.28 11.73,203.20 11.73,196.80 9.82,196.49 9.43,196.09 9.43,195.54 9.80,194.84 10.55,193.97 6.03,189.45 3.10,192.96 1.34,196.48 0.75,200.00 1.34,203.52 3.10,207.04">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="C4" type="priority" x="200.00" y="0.00" incLanes="B4C4_0 C1C4_0 C3C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_9_0 :C4_6_0 :C4_10_0 :C4_11_0" shape="196.80,11.73 203.20,11.73 203.51,9.82 203.91,9.43 204.46,9.43 205.16,9.80 206.03,10.55 210.55,6.03 207.04,3.10 203.52,1.34 200.00,0.75 196.48,1.34 192.96,3.10 189.45,6.03 193.97,10.55 195.54,9.43 196.09,9.43 196.49,9.82 196.72,10.58">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>

    <junction id=":B1_16_0" type="internal" x="301.87" y="200.92" incLanes=":B1_2_0 A1B1_0" intLanes=":B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_13_0 :B1_14_0"/>
    <junction id=":B1_17_0" type="internal" x="304.13" y="200.80" incLanes=":B1_3_0 A1B1_0 B2B1_0 B4B1_0" intLanes=":B1_4_0 :B1_9_0 :B1_14_0"/>
    <junction id=":B1_18_0" type="internal" x="294.24" y="199.07" incLanes=":B1_10_0 C1B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_5_0 :B1_6_0 :B1_13_0 :B1_14_0 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="289.47" y="199.20" incLanes=":B1_11_0 B2B1_0 B4B1_0 C1B1_0" intLanes=":B1_1_0 :B1_6_0 :B1_12_0"/>
    <junction id=":B2_16_0" type="internal" x="199.08" y="301.87" incLanes=":B2_2_0 A1B2_0" intLanes=":B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_13_0 :B2_14_0"/>
    <junction id=":B2_17_0" type="internal" x="199.20" y="304.13" incLanes=":B2_3_0 A1B2_0 B1B2_0 B3B2_0" intLanes=":B2_4_0 :B2_9_0 :B2_14_0"/>
    <junction id=":B2_18_0" type="internal" x="200.93" y="294.24" incLanes=":B2_10_0 C2B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_5_0 :B2_6_0 :B2_13_0 :B2_14_0 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="200.80" y="289.47" incLanes=":B2_11_0 B1B2_0 B3B2_0 C2B2_0" intLanes=":B2_1_0 :B2_6_0 :B2_12_0"/>
    <junction id=":B3_16_0" type="internal" x="105.76" y="200.93" incLanes=":B3_6_0 C3B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0"/>
    <junction id=":B3_17_0" type="internal" x="110.53" y="200.80" incLanes=":B3_7_0 B2B3_0 B4B3_0 C3B3_0" intLanes=":B3_2_0 :B3_8_0 :B3_13_0"/>
    <junction id=":B3_18_0" type="internal" x="98.13" y="199.08" incLanes=":B3_14_0 A1B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_9_0 :B3_10_0"/>
    <junction id=":B3_19_0" type="internal" x="95.87" y="199.20" incLanes=":B3_15_0 A1B3_0 B2B3_0 B4B3_0" intLanes=":B3_0_0 :B3_5_0 :B3_10_0"/>
    <junction id=":B4_16_0" type="internal" x="199.07" y="105.76" incLanes=":B4_2_0 C4B4_0" intLanes=":B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_13_0 :B4_14_0"/>
    <junction id=":B4_17_0" type="internal" x="199.20" y="110.53" incLanes=":B4_3_0 B1B4_0 B3B4_0 C4B4_0" intLanes=":B4_4_0 :B4_9_0 :B4_14_0"/>
    <junction id=":B4_18_0" type="internal" x="200.92" y="98.13" incLanes=":B4_10_0 A1B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_5_0 :B4_6_0 :B4_13_0 :B4_14_0 :B4_15_0"/>
    <junction id=":B4_19_0" type="internal" x="200.80" y="95.87" incLanes=":B4_11_0 A1B4_0 B1B4_0 B3B4_0" intLanes=":B4_1_0 :B4_6_0 :B4_12_0"/>
    <junction id=":C1_9_0" type="internal" x="397.19" y="198.68" incLanes=":C1_1_0 C2C1_0" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0"/>
    <junction id=":C1_10_0" type="internal" x="393.12" y="191.99" incLanes=":C1_2_0 B1C1_0 C2C1_0" intLanes=":C1_3_0 :C1_7_0"/>
    <junction id=":C1_11_0" type="internal" x="391.86" y="206.90" incLanes=":C1_8_0 B1C1_0 C4C1_0" intLanes=":C1_0_0 :C1_4_0"/>
    <junction id=":C2_9_0" type="internal" x="201.32" y="397.19" incLanes=":C2_1_0 C3C2_0" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0"/>
    <junction id=":C2_10_0" type="internal" x="208.01" y="393.12" incLanes=":C2_2_0 B2C2_0 C3C2_0" intLanes=":C2_3_0 :C2_7_0"/>
    <junction id=":C2_11_0" type="internal" x="193.10" y="391.86" incLanes=":C2_8_0 B2C2_0 C1C2_0" intLanes=":C2_0_0 :C2_4_0"/>
    <junction id=":C3_9_0" type="internal" x="2.81" y="201.32" incLanes=":C3_1_0 C4C3_0" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0"/>
    <junction id=":C3_10_0" type="internal" x="6.88" y="208.01" incLanes=":C3_2_0 B3C3_0 C4C3_0" intLanes=":C3_3_0 :C3_7_0"/>
    <junction id=":C3_11_0" type="internal" x="8.14" y="193.10" incLanes=":C3_8_0 B3C3_0 C2C3_0" intLanes=":C3_0_0 :C3_4_0"/>
    <junction id=":C4_9_0" type="internal" x="206.90" y="8.14" incLanes=":C4_5_0 B4C4_0 C3C4_0" intLanes=":C4_1_0 :C4_6_0"/>
    <junction id=":C4_10_0" type="internal" x="198.68" y="2.81" incLanes=":C4_7_0 C1C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0"/>
    <junction id=":C4_11_0" type="internal" x="191.99" y="6.88" incLanes=":C4_8_0 B4C4_0 C1C4_0" intLanes=":C4_0_0 :C4_4_0"/>

    <connection from="A1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_10_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_11_0" dir="t" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_10_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_11_0" dir="t" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" dir="s" state="M"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3A1" fromLane="0" toLane="0" via=":B3_7_0" dir="t" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_1_0" dir="s" state="M"/>
    <connection from="A1B4" to="B4B1" fromLane="0" toLane="0" via=":B4_2_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_3_0" dir="t" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_6_0" dir="l" state="M"/>
    <connection from="B1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_7_0" dir="t" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" dir="L" state="m"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_7_0" dir="t" state="m"/>
    <connection from="B1B4" to="B4A1" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="m"/>
    <connection from="B1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="R" state="m"/>
    <connection from="B1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_6_0" dir="l" state="m"/>
    <connection from="B1B4" to="B4B1" fromLane="0" toLane="0" via=":B4_7_0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C4" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="t" state="m"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" dir="l" state="M"/>
    <connection from="B2A1" to="A1B2" fromLane="0" toLane="0" via=":A1_3_0" dir="t" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B4" fromLane="0" toLane="0" via=":B1_13_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B2" fromLane="0" toLane="0" via=":B1_15_0" dir="t" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" dir="L" state="m"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="t" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_3_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="t" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="M"/>
    <connection from="B3A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" dir="t" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_13_0" dir="R" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B3" fromLane="0" toLane="0" via=":B2_15_0" dir="t" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_12_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B1" fromLane="0" toLane="0" via=":B4_13_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_14_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4B3" fromLane="0" toLane="0" via=":B4_15_0" dir="t" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" dir="t" state="m"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" dir="l" state="M"/>
    <connection from="B4A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" dir="t" state="M"/>
    <connection from="B4B1" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="B4B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" dir="L" state="m"/>
    <connection from="B4B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from="B4B1" to="B1B4" fromLane="0" toLane="0" via=":B1_7_0" dir="t" state="m"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" dir="R" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" dir="t" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4C1" fromLane="0" toLane="0" via=":C4_1_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_2_0" dir="t" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B4" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" dir="t" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="L" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="t" state="m"/>
    <connection from="C1C4" to="C4B4" fromLane="0" toLane="0" via=":C4_3_0" dir="r" state="M"/>
    <connection from="C1C4" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" dir="R" state="M"/>
    <connection from="C1C4" to="C4C1" fromLane="0" toLane="0" via=":C4_5_0" dir="t" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C4" fromLane="0" toLane="0" via=":C1_7_0" dir="R" state="M"/>
    <connection from="C2C1" to="C1C2" fromLane="0" toLane="0" via=":C1_8_0" dir="t" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_0_0" dir="L" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_1_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C2" fromLane="0" toLane="0" via=":C3_2_0" dir="t" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_12_0" dir="r" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_13_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_15_0" dir="t" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" dir="R" state="M"/>
    <connection from="C3C2" to="C2C3" fromLane="0" toLane="0" via=":C2_8_0" dir="t" state="m"/>
    <connection from="C3C4" to="C4C1" fromLane="0" toLane="0" via=":C4_6_0" dir="l" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4C3" fromLane="0" toLane="0" via=":C4_8_0" dir="t" state="m"/>
    <connection from="C4B4" to="B4B1" fromLane="0" toLane="0" via=":B4_8_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_9_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_10_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_11_0" dir="t" state="m"/>
    <connection from="C4C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="L" state="M"/>
    <connection from="C4C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="l" state="m"/>
    <connection from="C4C1" to="C1C4" fromLane="0" toLane="0" via=":C1_2_0" dir="t" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_7_0" dir="R" state="M"/>
    <connection from="C4C3" to="C3C4" fromLane="0" toLane="0" via=":C3_8_0" dir="t" state="m"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":A1_12" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B4" fromLane="0" toLane="0" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" via=":B1_17_0" dir="t" state="m"/>
    <connection from=":B1_17" to="B1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_7" to="B1B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_8" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_10" to="B1B2" fromLane="0" toLane="0" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="0" via=":B1_19_0" dir="t" state="m"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_14" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" via=":B2_17_0" dir="t" state="m"/>
    <connection from=":B2_17" to="B2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_10" to="B2B3" fromLane="0" toLane="0" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_11" to="B2A1" fromLane="0" toLane="0" via=":B2_19_0" dir="t" state="m"/>
    <connection from=":B2_19" to="B2A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_12" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_14" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="0" toLane="0" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_7" to="B3A1" fromLane="0" toLane="0" via=":B3_17_0" dir="t" state="m"/>
    <connection from=":B3_17" to="B3A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_8" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_14" to="B3B2" fromLane="0" toLane="0" via=":B3_18_0" dir="l" state="m"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_15" to="B3C3" fromLane="0" toLane="0" via=":B3_19_0" dir="t" state="m"/>
    <connection from=":B3_19" to="B3C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B1" fromLane="0" toLane="0" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4A1" fromLane="0" toLane="0" via=":B4_17_0" dir="t" state="m"/>
    <connection from=":B4_17" to="B4A1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_4" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_6" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_7" to="B4B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_8" to="B4B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_10" to="B4B3" fromLane="0" toLane="0" via=":B4_18_0" dir="l" state="m"/>
    <connection from=":B4_18" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_11" to="B4C4" fromLane="0" toLane="0" via=":B4_19_0" dir="t" state="m"/>
    <connection from=":B4_19" to="B4C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_12" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_14" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" via=":C1_9_0" dir="l" state="m"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_2" to="C1C4" fromLane="0" toLane="0" via=":C1_10_0" dir="t" state="m"/>
    <connection from=":C1_10" to="C1C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_3" to="C1C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="t" state="m"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" via=":C2_9_0" dir="l" state="m"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" via=":C2_10_0" dir="t" state="m"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" dir="t" state="m"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="0" via=":C3_9_0" dir="l" state="m"/>
    <connection from=":C3_9" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="0" via=":C3_10_0" dir="t" state="m"/>
    <connection from=":C3_10" to="C3C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_8" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" dir="t" state="m"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_3" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_5" to="C4C1" fromLane="0" toLane="0" via=":C4_9_0" dir="t" state="m"/>
    <connection from=":C4_9" to="C4C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_6" to="C4C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" via=":C4_10_0" dir="l" state="m"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="0" via=":C4_11_0" dir="t" state="m"/>
    <connection from=":C4_11" to="C4C3" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
