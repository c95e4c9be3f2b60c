<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,14700.00,190.00" origBoundary="0.00,0.00,14700.00,190.00" projParameter="!"/>

    <edge id="e0" from="a0" to="b0" priority="-1">
        <lane id="e0_0" index="0" speed="50.00" length="14700.00" shape="0.00,-1.60 14700.00,-1.60"/>
    </edge>
    <edge id="e1" from="a1" to="b1" priority="-1">
        <lane id="e1_0" index="0" speed="50.00" length="14700.00" shape="0.00,8.40 14700.00,8.40"/>
    </edge>
    <edge id="e10" from="a10" to="b10" priority="-1">
        <lane id="e10_0" index="0" speed="50.00" length="14700.00" shape="0.00,98.40 14700.00,98.40"/>
    </edge>
    <edge id="e11" from="a11" to="b11" priority="-1">
        <lane id="e11_0" index="0" speed="50.00" length="14700.00" shape="0.00,108.40 14700.00,108.40"/>
    </edge>
    <edge id="e12" from="a12" to="b12" priority="-1">
        <lane id="e12_0" index="0" speed="50.00" length="14700.00" shape="0.00,118.40 14700.00,118.40"/>
    </edge>
    <edge id="e13" from="a13" to="b13" priority="-1">
        <lane id="e13_0" index="0" speed="50.00" length="14700.00" shape="0.00,128.40 14700.00,128.40"/>
    </edge>
    <edge id="e14" from="a14" to="b14" priority="-1">
        <lane id="e14_0" index="0" speed="50.00" length="14700.00" shape="0.00,138.40 14700.00,138.40"/>
    </edge>
    <edge id="e15" from="a15" to="b15" priority="-1">
        <lane id="e15_0" index="0" speed="50.00" length="14700.00" shape="0.00,148.40 14700.00,148.40"/>
    </edge>
    <edge id="e16" from="a16" to="b16" priority="-1">
        <lane id="e16_0" index="0" speed="50.00" length="14700.00" shape="0.00,158.40 14700.00,158.40"/>
    </edge>
    <edge id="e17" from="a17" to="b17" priority="-1">
        <lane id="e17_0" index="0" speed="50.00" length="14700.00" shape="0.00,168.40 14700.00,168.40"/>
    </edge>
    <edge id="e18" from="a18" to="b18" priority="-1">
        <lane id="e18_0" index="0" speed="50.00" length="14700.00" shape="0.00,178.40 14700.00,178.40"/>
    </edge>
    <edge id="e19" from="a19" to="b19" priority="-1">
        <lane id="e19_0" index="0" speed="50.00" length="14700.00" shape="0.00,188.40 14700.00,188.40"/>
    </edge>
    <edge id="e2" from="a2" to="b2" priority="-1">
        <lane id="e2_0" index="0" speed="50.00" length="14700.00" shape="0.00,18.40 14700.00,18.40"/>
    </edge>
    <edge id="e3" from="a3" to="b3" priority="-1">
        <lane id="e3_0" index="0" speed="50.00" length="14700.00" shape="0.00,28.40 14700.00,28.40"/>
    </edge>
    <edge id="e4" from="a4" to="b4" priority="-1">
        <lane id="e4_0" index="0" speed="50.00" length="14700.00" shape="0.00,38.40 14700.00,38.40"/>
    </edge>
    <edge id="e5" from="a5" to="b5" priority="-1">
        <lane id="e5_0" index="0" speed="50.00" length="14700.00" shape="0.00,48.40 14700.00,48.40"/>
    </edge>
    <edge id="e6" from="a6" to="b6" priority="-1">
        <lane id="e6_0" index="0" speed="50.00" length="14700.00" shape="0.00,58.40 14700.00,58.40"/>
    </edge>
    <edge id="e7" from="a7" to="b7" priority="-1">
        <lane id="e7_0" index="0" speed="50.00" length="14700.00" shape="0.00,68.40 14700.00,68.40"/>
    </edge>
    <edge id="e8" from="a8" to="b8" priority="-1">
        <lane id="e8_0" index="0" speed="50.00" length="14700.00" shape="0.00,78.40 14700.00,78.40"/>
    </edge>
    <edge id="e9" from="a9" to="b9" priority="-1">
        <lane id="e9_0" index="0" speed="50.00" length="14700.00" shape="0.00,88.40 14700.00,88.40"/>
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
    <junction id="a3" type="dead_end" x="0.00" y="30.00" incLanes="" intLanes="" shape="0.00,30.00 0.00,26.80"/>
    <junction id="a4" type="dead_end" x="0.00" y="40.00" incLanes="" intLanes="" shape="0.00,40.00 0.00,36.80"/>
    <junction id="a5" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="a6" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,56.80"/>
    <junction id="a7" type="dead_end" x="0.00" y="70.00" incLanes="" intLanes="" shape="0.00,70.00 0.00,66.80"/>
    <junction id="a8" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,76.80"/>
    <junction id="a9" type="dead_end" x="0.00" y="90.00" incLanes="" intLanes="" shape="0.00,90.00 0.00,86.80"/>
    <junction id="b0" type="dead_end" x="14700.00" y="0.00" incLanes="e0_0" intLanes="" shape="14700.00,-3.20 14700.00,0.00"/>
    <junction id="b1" type="dead_end" x="14700.00" y="10.00" incLanes="e1_0" intLanes="" shape="14700.00,6.80 14700.00,10.00"/>
    <junction id="b10" type="dead_end" x="14700.00" y="100.00" incLanes="e10_0" intLanes="" shape="14700.00,96.80 14700.00,100.00"/>
    <junction id="b11" type="dead_end" x="14700.00" y="110.00" incLanes="e11_0" intLanes="" shape="14700.00,106.80 14700.00,110.00"/>
    <junction id="b12" type="dead_end" x="14700.00" y="120.00" incLanes="e12_0" intLanes="" shape="14700.00,116.80 14700.00,120.00"/>
    <junction id="b13" type="dead_end" x="14700.00" y="130.00" incLanes="e13_0" intLanes="" shape="14700.00,126.80 14700.00,130.00"/>
    <junction id="b14" type="dead_end" x="14700.00" y="140.00" incLanes="e14_0" intLanes="" shape="14700.00,136.80 14700.00,140.00"/>
    <junction id="b15" type="dead_end" x="14700.00" y="150.00" incLanes="e15_0" intLanes="" shape="14700.00,146.80 14700.00,150.00"/>
    <junction id="b16" type="dead_end" x="14700.00" y="160.00" incLanes="e16_0" intLanes="" shape="14700.00,156.80 14700.00,160.00"/>
    <junction id="b17" type="dead_end" x="14700.00" y="170.00" incLanes="e17_0" intLanes="" shape="14700.00,166.80 14700.00,170.00"/>
    <junction id="b18" type="dead_end" x="14700.00" y="180.00" incLanes="e18_0" intLanes="" shape="14700.00,176.80 14700.00,180.00"/>
    <junction id="b19" type="dead_end" x="14700.00" y="190.00" incLanes="e19_0" intLanes="" shape="14700.00,186.80 14700.00,190.00"/>
    <junction id="b2" type="dead_end" x="14700.00" y="20.00" incLanes="e2_0" intLanes="" shape="14700.00,16.80 14700.00,20.00"/>
    <junction id="b3" type="dead_end" x="14700.00" y="30.00" incLanes="e3_0" intLanes="" shape="14700.00,26.80 14700.00,30.00"/>
    <junction id="b4" type="dead_end" x="14700.00" y="40.00" incLanes="e4_0" intLanes="" shape="14700.00,36.80 14700.00,40.00"/>
    <junction id="b5" type="dead_end" x="14700.00" y="50.00" incLanes="e5_0" intLanes="" shape="14700.00,46.80 14700.00,50.00"/>
    <junction id="b6" type="dead_end" x="14700.00" y="60.00" incLanes="e6_0" intLanes="" shape="14700.00,56.80 14700.00,60.00"/>
    <junction id="b7" type="dead_end" x="14700.00" y="70.00" incLanes="e7_0" intLanes="" shape="14700.00,66.80 14700.00,70.00"/>
    <junction id="b8" type="dead_end" x="14700.00" y="80.00" incLanes="e8_0" intLanes="" shape="14700.00,76.80 14700.00,80.00"/>
    <junction id="b9" type="dead_end" x="14700.00" y="90.00" incLanes="e9_0" intLanes="" shape="14700.00,86.80 14700.00,90.00"/>

</net>
