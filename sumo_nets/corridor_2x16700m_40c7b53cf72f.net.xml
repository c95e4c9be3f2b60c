<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,16700.00,10.00" origBoundary="0.00,0.00,16700.00,10.00" projParameter="!"/>

    <edge id="e0" from="a0" to="b0" priority="-1">
        <lane id="e0_0" index="0" speed="50.00" length="16700.00" shape="0.00,-1.60 16700.00,-1.60"/>
    </edge>
    <edge id="e1" from="a1" to="b1" priority="-1">
        <lane id="e1_0" index="0" speed="50.00" length="16700.00" shape="0.00,8.40 16700.00,8.40"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="a1" type="dead_end" x="0.00" y="10.00" incLanes="" intLanes="" shape="0.00,10.00 0.00,6.80"/>
    <junction id="b0" type="dead_end" x="16700.00" y="0.00" incLanes="e0_0" intLanes="" shape="16700.00,-3.20 16700.00,0.00"/>
    <junction id="b1" type="dead_end" x="16700.00" y="10.00" incLanes="e1_0" intLanes="" shape="16700.00,6.80 16700.00,10.00"/>

</net>
