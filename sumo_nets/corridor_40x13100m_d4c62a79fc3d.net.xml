<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,13100.00,390.00" origBoundary="0.00,0.00,13100.00,390.00" projParameter="!"/>

    <edge id="e0" from="a0" to="b0" priority="-1">
        <lane id="e0_0" index="0" speed="50.00" length="13100.00" shape="0.00,-1.60 13100.00,-1.60"/>
    </edge>
    <edge id="e1" from="a1" to="b1" priority="-1">
        <lane id="e1_0" index="0" speed="50.00" length="13100.00" shape="0.00,8.40 13100.00,8.40"/>
    </edge>
    <edge id="e10" from="a10" to="b10" priority="-1">
        <lane id="e10_0" index="0" speed="50.00" length="13100.00" shape="0.00,98.40 13100.00,98.40"/>
    </edge>
    <edge id="e11" from="a11" to="b11" priority="-1">
        <lane id="e11_0" index="0" speed="50.00" length="13100.00" shape="0.00,108.40 13100.00,108.40"/>
    </edge>
    <edge id="e12" from="a12" to="b12" priority="-1">
        <lane id="e12_0" index="0" speed="50.00" length="13100.00" shape="0.00,118.40 13100.00,118.40"/>
    </edge>
    <edge id="e13" from="a13" to="b13" priority="-1">
        <lane id="e13_0" index="0" speed="50.00" length="13100.00" shape="0.00,128.40 13100.00,128.40"/>
    </edge>
    <edge id="e14" from="a14" to="b14" priority="-1">
        <lane id="e14_0" index="0" speed="50.00" length="13100.00" shape="0.00,138.40 13100.00,138.40"/>
    </edge>
    <edge id="e15" from="a15" to="b15" priority="-1">
        <lane id="e15_0" index="0" speed="50.00" length="13100.00" shape="0.00,148.40 13100.00,148.40"/>
    </edge>
    <edge id="e16" from="a16" to="b16" priority="-1">
        <lane id="e16_0" index="0" speed="50.00" length="13100.00" shape="0.00,158.40 13100.00,158.40"/>
    </edge>
    <edge id="e17" from="a17" to="b17" priority="-1">
        <lane id="e17_0" index="0" speed="50.00" length="13100.00" shape="0.00,168.40 13100.00,168.40"/>
    </edge>
    <edge id="e18" from="a18" to="b18" priority="-1">
        <lane id="e18_0" index="0" speed="50.00" length="13100.00" shape="0.00,178.40 13100.00,178.40"/>
    </edge>
    <edge id="e19" from="a19" to="b19" priority="-1">
        <lane id="e19_0" index="0" speed="50.00" length="13100.00" shape="0.00,188.40 13100.00,188.40"/>
    </edge>
    <edge id="e2" from="a2" to="b2" priority="-1">
        <lane id="e2_0" index="0" speed="50.00" length="13100.00" shape="0.00,18.40 13100.00,18.40"/>
    </edge>
    <edge id="e20" from="a20" to="b20" priority="-1">
        <lane id="e20_0" index="0" speed="50.00" length="13100.00" shape="0.00,198.40 13100.00,198.40"/>
    </edge>
    <edge id="e21" from="a21" to="b21" priority="-1">
        <lane id="e21_0" index="0" speed="50.00" length="13100.00" shape="0.00,208.40 13100.00,208.40"/>
    </edge>
    <edge id="e22" from="a22" to="b22" priority="-1">
        <lane id="e22_0" index="0" speed="50.00" length="13100.00" shape="0.00,218.40 13100.00,218.40"/>
    </edge>
    <edge id="e23" from="a23" to="b23" priority="-1">
        <lane id="e23_0" index="0" speed="50.00" length="13100.00" shape="0.00,228.40 13100.00,228.40"/>
    </edge>
    <edge id="e24" from="a24" to="b24" priority="-1">
        <lane id="e24_0" index="0" speed="50.00" length="13100.00" shape="0.00,238.40 13100.00,238.40"/>
    </edge>
    <edge id="e25" from="a25" to="b25" priority="-1">
        <lane id="e25_0" index="0" speed="50.00" length="13100.00" shape="0.00,248.40 13100.00,248.40"/>
    </edge>
    <edge id="e26" from="a26" to="b26" priority="-1">
        <lane id="e26_0" index="0" speed="50.00" length="13100.00" shape="0.00,258.40 13100.00,258.40"/>
    </edge>
    <edge id="e27" from="a27" to="b27" priority="-1">
        <lane id="e27_0" index="0" speed="50.00" length="13100.00" shape="0.00,268.40 13100.00,268.40"/>
    </edge>
    <edge id="e28" from="a28" to="b28" priority="-1">
        <lane id="e28_0" index="0" speed="50.00" length="13100.00" shape="0.00,278.40 13100.00,278.40"/>
    </edge>
    <edge id="e29" from="a29" to="b29" priority="-1">
        <lane id="e29_0" index="0" speed="50.00" length="13100.00" shape="0.00,288.40 13100.00,288.40"/>
    </edge>
    <edge id="e3" from="a3" to="b3" priority="-1">
        <lane id="e3_0" index="0" speed="50.00" length="13100.00" shape="0.00,28.40 13100.00,28.40"/>
    </edge>
    <edge id="e30" from="a30" to="b30" priority="-1">
        <lane id="e30_0" index="0" speed="50.00" length="13100.00" shape="0.00,298.40 13100.00,298.40"/>
    </edge>
    <edge id="e31" from="a31" to="b31" priority="-1">
        <lane id="e31_0" index="0" speed="50.00" length="13100.00" shape="0.00,308.40 13100.00,308.40"/>
    </edge>
    <edge id="e32" from="a32" to="b32" priority="-1">
        <lane id="e32_0" index="0" speed="50.00" length="13100.00" shape="0.00,318.40 13100.00,318.40"/>
    </edge>
    <edge id="e33" from="a33" to="b33" priority="-1">
        <lane id="e33_0" index="0" speed="50.00" length="13100.00" shape="0.00,328.40 13100.00,328.40"/>
    </edge>
    <edge id="e34" from="a34" to="b34" priority="-1">
        <lane id="e34_0" index="0" speed="50.00" length="13100.00" shape="0.00,338.40 13100.00,338.40"/>
    </edge>
    <edge id="e35" from="a35" to="b35" priority="-1">
        <lane id="e35_0" index="0" speed="50.00" length="13100.00" shape="0.00,348.40 13100.00,348.40"/>
    </edge>
    <edge id="e36" from="a36" to="b36" priority="-1">
        <lane id="e36_0" index="0" speed="50.00" length="13100.00" shape="0.00,358.40 13100.00,358.40"/>
    </edge>
    <edge id="e37" from="a37" to="b37" priority="-1">
        <lane id="e37_0" index="0" speed="50.00" length="13100.00" shape="0.00,368.40 13100.00,368.40"/>
    </edge>
    <edge id="e38" from="a38" to="b38" priority="-1">
        <lane id="e38_0" index="0" speed="50.00" length="13100.00" shape="0.00,378.40 13100.00,378.40"/>
    </edge>
    <edge id="e39" from="a39" to="b39" priority="-1">
        <lane id="e39_0" index="0" speed="50.00" length="13100.00" shape="0.00,388.40 13100.00,388.40"/>
    </edge>
    <edge id="e4" from="a4" to="b4" priority="-1">
        <lane id="e4_0" index="0" speed="50.00" length="13100.00" shape="0.00,38.40 13100.00,38.40"/>
    </edge>
    <edge id="e5" from="a5" to="b5" priority="-1">
        <lane id="e5_0" index="0" speed="50.00" length="13100.00" shape="0.00,48.40 13100.00,48.40"/>
    </edge>
    <edge id="e6" from="a6" to="b6" priority="-1">
        <lane id="e6_0" index="0" speed="50.00" length="13100.00" shape="0.00,58.40 13100.00,58.40"/>
    </edge>
    <edge id="e7" from="a7" to="b7" priority="-1">
        <lane id="e7_0" index="0" speed="50.00" length="13100.00" shape="0.00,68.40 13100.00,68.40"/>
    </edge>
    <edge id="e8" from="a8" to="b8" priority="-1">
        <lane id="e8_0" index="0" speed="50.00" length="13100.00" shape="0.00,78.40 13100.00,78.40"/>
    </edge>
    <edge id="e9" from="a9" to="b9" priority="-1">
        <lane id="e9_0" index="0" speed="50.00" length="13100.00" shape="0.00,88.40 13100.00,88.40"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="a1" type="dead_end" x="0.00" y="10.00" incLanes="" intLanes="" shape="0.00,10.00 0.00,6.80"/>
    <junction id="a10" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,96.80"/>
    <junction id="a11" type="dead_end" x="0.00" y="110.00" incLanes="" intLanes="" shape="0.00,110.00 0.00,106.80"/>
    <junction id="a12" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,116.80"/>
    <junction id="a13" type="dead_end" x="0.00" y="130.00" incLanes="" intLanes="" shape="0.00,130.00 0.00,126.80"/>
    <junction id="a14" type="dead_end" x="0.00" y="140.00" incLanes="" intLanes="" shape="0.00,140.00 0.00,136.80"/>
    <junction id="a15" type="dead_end" x="0.00" y="150.00" incLanes="" intLanes="" shape="0.00,150.00 0.00,146.80"/>
    <junction id="a16" type="dead_end" x="0.00" y="160.00" incLanes="" intLanes="" shape="0.00,160.00 0.00,156.80"/>
    <junction id="a17" type="dead_end" x="0.00" y="170.00" incLanes="" intLanes="" shape="0.00,170.00 0.00,166.80"/>
    <junction id="a18" type="dead_end" x="0.00" y="180.00" incLanes="" intLanes="" shape="0.00,180.00 0.00,176.80"/>
    <junction id="a19" type="dead_end" x="0.00" y="190.00" incLanes="" intLanes="" shape="0.00,190.00 0.00,186.80"/>
    <junction id="a2" type="dead_end" x="0.00" y="20.00" incLanes="" intLanes="" shape="0.00,20.00 0.00,16.80"/>
    <junction id="a20" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="a21" type="dead_end" x="0.00" y="210.00" incLanes="" intLanes="" shape="0.00,210.00 0.00,206.80"/>
    <junction id="a22" type="dead_end" x="0.00" y="220.00" incLanes="" intLanes="" shape="0.00,220.00 0.00,216.80"/>
    <junction id="a23" type="dead_end" x="0.00" y="230.00" incLanes="" intLanes="" shape="0.00,230.00 0.00,226.80"/>
    <junction id="a24" type="dead_end" x="0.00" y="240.00" incLanes="" intLanes="" shape="0.00,240.00 0.00,236.80"/>
    <junction id="a25" type="dead_end" x="0.00" y="250.00" incLanes="" intLanes="" shape="0.00,250.00 0.00,246.80"/>
    <junction id="a26" type="dead_end" x="0.00" y="260.00" incLanes="" intLanes="" shape="0.00,260.00 0.00,256.80"/>
    <junction id="a27" type="dead_end" x="0.00" y="270.00" incLanes="" intLanes="" shape="0.00,270.00 0.00,266.80"/>
    <junction id="a28" type="dead_end" x="0.00" y="280.00" incLanes="" intLanes="" shape="0.00,280.00 0.00,276.80"/>
    <junction id="a29" type="dead_end" x="0.00" y="290.00" incLanes="" intLanes="" shape="0.00,290.00 0.00,286.80"/>
    <junction id="a3" type="dead_end" x="0.00" y="30.00" incLanes="" intLanes="" shape="0.00,30.00 0.00,26.80"/>
    <junction id="a30" type="dead_end" x="0.00" y="300.00" incLanes="" intLanes="" shape="0.00,300.00 0.00,296.80"/>
    <junction id="a31" type="dead_end" x="0.00" y="310.00" incLanes="" intLanes="" shape="0.00,310.00 0.00,306.80"/>
    <junction id="a32" type="dead_end" x="0.00" y="320.00" incLanes="" intLanes="" shape="0.00,320.00 0.00,316.80"/>
    <junction id="a33" type="dead_end" x="0.00" y="330.00" incLanes="" intLanes="" shape="0.00,330.00 0.00,326.80"/>
    <junction id="a34" type="dead_end" x="0.00" y="340.00" incLanes="" intLanes="" shape="0.00,340.00 0.00,336.80"/>
    <junction id="a35" type="dead_end" x="0.00" y="350.00" incLanes="" intLanes="" shape="0.00,350.00 0.00,346.80"/>
    <junction id="a36" type="dead_end" x="0.00" y="360.00" incLanes="" intLanes="" shape="0.00,360.00 0.00,356.80"/>
    <junction id="a37" type="dead_end" x="0.00" y="370.00" incLanes="" intLanes="" shape="0.00,370.00 0.00,366.80"/>
    <junction id="a38" type="dead_end" x="0.00" y="380.00" incLanes="" intLanes="" shape="0.00,380.00 0.00,376.80"/>
    <junction id="a39" type="dead_end" x="0.00" y="390.00" incLanes="" intLanes="" shape="0.00,390.00 0.00,386.80"/>
    <junction id="a4" type="dead_end" x="0.00" y="40.00" incLanes="" intLanes="" shape="0.00,40.00 0.00,36.80"/>
    <junction id="a5" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="a6" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,56.80"/>
    <junction id="a7" type="dead_end" x="0.00" y="70.00" incLanes="" intLanes="" shape="0.00,70.00 0.00,66.80"/>
    <junction id="a8" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,76.80"/>
    <junction id="a9" type="dead_end" x="0.00" y="90.00" incLanes="" intLanes="" shape="0.00,90.00 0.00,86.80"/>
    <junction id="b0" type="dead_end" x="13100.00" y="0.00" incLanes="e0_0" intLanes="" shape="13100.00,-3.20 13100.00,0.00"/>
    <junction id="b1" type="dead_end" x="13100.00" y="10.00" incLanes="e1_0" intLanes="" shape="13100.00,6.80 13100.00,10.00"/>
    <junction id="b10" type="dead_end" x="13100.00" y="100.00" incLanes="e10_0" intLanes="" shape="13100.00,96.80 13100.00,100.00"/>
    <junction id="b11" type="dead_end" x="13100.00" y="110.00" incLanes="e11_0" intLanes="" shape="13100.00,106.80 13100.00,110.00"/>
    <junction id="b12" type="dead_end" x="13100.00" y="120.00" incLanes="e12_0" intLanes="" shape="13100.00,116.80 13100.00,120.00"/>
    <junction id="b13" type="dead_end" x="13100.00" y="130.00" incLanes="e13_0" intLanes="" shape="13100.00,126.80 13100.00,130.00"/>
    <junction id="b14" type="dead_end" x="13100.00" y="140.00" incLanes="e14_0" intLanes="" shape="13100.00,136.80 13100.00,140.00"/>
    <junction id="b15" type="dead_end" x="13100.00" y="150.00" incLanes="e15_0" intLanes="" shape="13100.00,146.80 13100.00,150.00"/>
    <junction id="b16" type="dead_end" x="13100.00" y="160.00" incLanes="e16_0" intLanes="" shape="13100.00,156.80 13100.00,160.00"/>
    <junction id="b17" type="dead_end" x="13100.00" y="170.00" incLanes="e17_0" intLanes="" shape="13100.00,166.80 13100.00,170.00"/>
    <junction id="b18" type="dead_end" x="13100.00" y="180.00" incLanes="e18_0" intLanes="" shape="13100.00,176.80 13100.00,180.00"/>
    <junction id="b19" type="dead_end" x="13100.00" y="190.00" incLanes="e19_0" intLanes="" shape="13100.00,186.80 13100.00,190.00"/>
    <junction id="b2" type="dead_end" x="13100.00" y="20.00" incLanes="e2_0" intLanes="" shape="13100.00,16.80 13100.00,20.00"/>
    <junction id="b20" type="dead_end" x="13100.00" y="200.00" incLanes="e20_0" intLanes="" shape="13100.00,196.80 13100.00,200.00"/>
    <junction id="b21" type="dead_end" x="13100.00" y="210.00" incLanes="e21_0" intLanes="" shape="13100.00,206.80 13100.00,210.00"/>
    <junction id="b22" type="dead_end" x="13100.00" y="220.00" incLanes="e22_0" intLanes="" shape="13100.00,216.80 13100.00,220.00"/>
    <junction id="b23" type="dead_end" x="13100.00" y="230.00" incLanes="e23_0" intLanes="" shape="13100.00,226.80 13100.00,230.00"/>
    <junction id="b24" type="dead_end" x="13100.00" y="240.00" incLanes="e24_0" intLanes="" shape="13100.00,236.80 13100.00,240.00"/>
    <junction id="b25" type="dead_end" x="13100.00" y="250.00" incLanes="e25_0" intLanes="" shape="13100.00,246.80 13100.00,250.00"/>
    <junction id="b26" type="dead_end" x="13100.00" y="260.00" incLanes="e26_0" intLanes="" shape="13100.00,256.80 13100.00,260.00"/>
    <junction id="b27" type="dead_end" x="13100.00" y="270.00" incLanes="e27_0" intLanes="" shape="13100.00,266.80 13100.00,270.00"/>
    <junction id="b28" type="dead_end" x="13100.00" y="280.00" incLanes="e28_0" intLanes="" shape="13100.00,276.80 13100.00,280.00"/>
    <junction id="b29" type="dead_end" x="13100.00" y="290.00" incLanes="e29_0" intLanes="" shape="13100.00,286.80 13100.00,290.00"/>
    <junction id="b3" type="dead_end" x="13100.00" y="30.00" incLanes="e3_0" intLanes="" shape="13100.00,26.80 13100.00,30.00"/>
    <junction id="b30" type="dead_end" x="13100.00" y="300.00" incLanes="e30_0" intLanes="" shape="13100.00,296.80 13100.00,300.00"/>
    <junction id="b31" type="dead_end" x="13100.00" y="310.00" incLanes="e31_0" intLanes="" shape="13100.00,306.80 13100.00,310.00"/>
    <junction id="b32" type="dead_end" x="13100.00" y="320.00" incLanes="e32_0" intLanes="" shape="13100.00,316.80 13100.00,320.00"/>
    <junction id="b33" type="dead_end" x="13100.00" y="330.00" incLanes="e33_0" intLanes="" shape="13100.00,326.80 13100.00,330.00"/>
    <junction id="b34" type="dead_end" x="13100.00" y="340.00" incLanes="e34_0" intLanes="" shape="13100.00,336.80 13100.00,340.00"/>
    <junction id="b35" type="dead_end" x="13100.00" y="350.00" incLanes="e35_0" intLanes="" shape="13100.00,346.80 13100.00,350.00"/>
    <junction id="b36" type="dead_end" x="13100.00" y="360.00" incLanes="e36_0" intLanes="" shape="13100.00,356.80 13100.00,360.00"/>
    <junction id="b37" type="dead_end" x="13100.00" y="370.00" incLanes="e37_0" intLanes="" shape="13100.00,366.80 13100.00,370.00"/>
    <junction id="b38" type="dead_end" x="13100.00" y="380.00" incLanes="e38_0" intLanes="" shape="13100.00,376.80 13100.00,380.00"/>
    <junction id="b39" type="dead_end" x="13100.00" y="390.00" incLanes="e39_0" intLanes="" shape="13100.00,386.80 13100.00,390.00"/>
    <junction id="b4" type="dead_end" x="13100.00" y="40.00" incLanes="e4_0" intLanes="" shape="13100.00,36.80 13100.00,40.00"/>
    <junction id="b5" type="dead_end" x="13100.00" y="50.00" incLanes="e5_0" intLanes="" shape="13100.00,46.80 13100.00,50.00"/>
    <junction id="b6" type="dead_end" x="13100.00" y="60.00" incLanes="e6_0" intLanes="" shape="13100.00,56.80 13100.00,60.00"/>
    <junction id="b7" type="dead_end" x="13100.00" y="70.00" incLanes="e7_0" intLanes="" shape="13100.00,66.80 13100.00,70.00"/>
    <junction id="b8" type="dead_end" x="13100.00" y="80.00" incLanes="e8_0" intLanes="" shape="13100.00,76.80 13100.00,80.00"/>
    <junction id="b9" type="dead_end" x="13100.00" y="90.00" incLanes="e9_0" intLanes="" shape="13100.00,86.80 13100.00,90.00"/>

</net>
