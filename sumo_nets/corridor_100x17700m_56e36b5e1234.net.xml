<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,17700.00,990.00" origBoundary="0.00,0.00,17700.00,990.00" projParameter="!"/>

    <edge id="e0" from="a0" to="b0" priority="-1">
        <lane id="e0_0" index="0" speed="50.00" length="17700.00" shape="0.00,-1.60 17700.00,-1.60"/>
    </edge>
    <edge id="e1" from="a1" to="b1" priority="-1">
        <lane id="e1_0" index="0" speed="50.00" length="17700.00" shape="0.00,8.40 17700.00,8.40"/>
    </edge>
    <edge id="e10" from="a10" to="b10" priority="-1">
        <lane id="e10_0" index="0" speed="50.00" length="17700.00" shape="0.00,98.40 17700.00,98.40"/>
    </edge>
    <edge id="e11" from="a11" to="b11" priority="-1">
        <lane id="e11_0" index="0" speed="50.00" length="17700.00" shape="0.00,108.40 17700.00,108.40"/>
    </edge>
    <edge id="e12" from="a12" to="b12" priority="-1">
        <lane id="e12_0" index="0" speed="50.00" length="17700.00" shape="0.00,118.40 17700.00,118.40"/>
    </edge>
    <edge id="e13" from="a13" to="b13" priority="-1">
        <lane id="e13_0" index="0" speed="50.00" length="17700.00" shape="0.00,128.40 17700.00,128.40"/>
    </edge>
    <edge id="e14" from="a14" to="b14" priority="-1">
        <lane id="e14_0" index="0" speed="50.00" length="17700.00" shape="0.00,138.40 17700.00,138.40"/>
    </edge>
    <edge id="e15" from="a15" to="b15" priority="-1">
        <lane id="e15_0" index="0" speed="50.00" length="17700.00" shape="0.00,148.40 17700.00,148.40"/>
    </edge>
    <edge id="e16" from="a16" to="b16" priority="-1">
        <lane id="e16_0" index="0" speed="50.00" length="17700.00" shape="0.00,158.40 17700.00,158.40"/>
    </edge>
    <edge id="e17" from="a17" to="b17" priority="-1">
        <lane id="e17_0" index="0" speed="50.00" length="17700.00" shape="0.00,168.40 17700.00,168.40"/>
    </edge>
    <edge id="e18" from="a18" to="b18" priority="-1">
        <lane id="e18_0" index="0" speed="50.00" length="17700.00" shape="0.00,178.40 17700.00,178.40"/>
    </edge>
    <edge id="e19" from="a19" to="b19" priority="-1">
        <lane id="e19_0" index="0" speed="50.00" length="17700.00" shape="0.00,188.40 17700.00,188.40"/>
    </edge>
    <edge id="e2" from="a2" to="b2" priority="-1">
        <lane id="e2_0" index="0" speed="50.00" length="17700.00" shape="0.00,18.40 17700.00,18.40"/>
    </edge>
    <edge id="e20" from="a20" to="b20" priority="-1">
        <lane id="e20_0" index="0" speed="50.00" length="17700.00" shape="0.00,198.40 17700.00,198.40"/>
    </edge>
    <edge id="e21" from="a21" to="b21" priority="-1">
        <lane id="e21_0" index="0" speed="50.00" length="17700.00" shape="0.00,208.40 17700.00,208.40"/>
    </edge>
    <edge id="e22" from="a22" to="b22" priority="-1">
        <lane id="e22_0" index="0" speed="50.00" length="17700.00" shape="0.00,218.40 17700.00,218.40"/>
    </edge>
    <edge id="e23" from="a23" to="b23" priority="-1">
        <lane id="e23_0" index="0" speed="50.00" length="17700.00" shape="0.00,228.40 17700.00,228.40"/>
    </edge>
    <edge id="e24" from="a24" to="b24" priority="-1">
        <lane id="e24_0" index="0" speed="50.00" length="17700.00" shape="0.00,238.40 17700.00,238.40"/>
    </edge>
    <edge id="e25" from="a25" to="b25" priority="-1">
        <lane id="e25_0" index="0" speed="50.00" length="17700.00" shape="0.00,248.40 17700.00,248.40"/>
    </edge>
    <edge id="e26" from="a26" to="b26" priority="-1">
        <lane id="e26_0" index="0" speed="50.00" length="17700.00" shape="0.00,258.40 17700.00,258.40"/>
    </edge>
    <edge id="e27" from="a27" to="b27" priority="-1">
        <lane id="e27_0" index="0" speed="50.00" length="17700.00" shape="0.00,268.40 17700.00,268.40"/>
    </edge>
    <edge id="e28" from="a28" to="b28" priority="-1">
        <lane id="e28_0" index="0" speed="50.00" length="17700.00" shape="0.00,278.40 17700.00,278.40"/>
    </edge>
    <edge id="e29" from="a29" to="b29" priority="-1">
        <lane id="e29_0" index="0" speed="50.00" length="17700.00" shape="0.00,288.40 17700.00,288.40"/>
    </edge>
    <edge id="e3" from="a3" to="b3" priority="-1">
        <lane id="e3_0" index="0" speed="50.00" length="17700.00" shape="0.00,28.40 17700.00,28.40"/>
    </edge>
    <edge id="e30" from="a30" to="b30" priority="-1">
        <lane id="e30_0" index="0" speed="50.00" length="17700.00" shape="0.00,298.40 17700.00,298.40"/>
    </edge>
    <edge id="e31" from="a31" to="b31" priority="-1">
        <lane id="e31_0" index="0" speed="50.00" length="17700.00" shape="0.00,308.40 17700.00,308.40"/>
    </edge>
    <edge id="e32" from="a32" to="b32" priority="-1">
        <lane id="e32_0" index="0" speed="50.00" length="17700.00" shape="0.00,318.40 17700.00,318.40"/>
    </edge>
    <edge id="e33" from="a33" to="b33" priority="-1">
        <lane id="e33_0" index="0" speed="50.00" length="17700.00" shape="0.00,328.40 17700.00,328.40"/>
    </edge>
    <edge id="e34" from="a34" to="b34" priority="-1">
        <lane id="e34_0" index="0" speed="50.00" length="17700.00" shape="0.00,338.40 17700.00,338.40"/>
    </edge>
    <edge id="e35" from="a35" to="b35" priority="-1">
        <lane id="e35_0" index="0" speed="50.00" length="17700.00" shape="0.00,348.40 17700.00,348.40"/>
    </edge>
    <edge id="e36" from="a36" to="b36" priority="-1">
        <lane id="e36_0" index="0" speed="50.00" length="17700.00" shape="0.00,358.40 17700.00,358.40"/>
    </edge>
    <edge id="e37" from="a37" to="b37" priority="-1">
        <lane id="e37_0" index="0" speed="50.00" length="17700.00" shape="0.00,368.40 17700.00,368.40"/>
    </edge>
    <edge id="e38" from="a38" to="b38" priority="-1">
        <lane id="e38_0" index="0" speed="50.00" length="17700.00" shape="0.00,378.40 17700.00,378.40"/>
    </edge>
    <edge id="e39" from="a39" to="b39" priority="-1">
        <lane id="e39_0" index="0" speed="50.00" length="17700.00" shape="0.00,388.40 17700.00,388.40"/>
    </edge>
    <edge id="e4" from="a4" to="b4" priority="-1">
        <lane id="e4_0" index="0" speed="50.00" length="17700.00" shape="0.00,38.40 17700.00,38.40"/>
    </edge>
    <edge id="e40" from="a40" to="b40" priority="-1">
        <lane id="e40_0" index="0" speed="50.00" length="17700.00" shape="0.00,398.40 17700.00,398.40"/>
    </edge>
    <edge id="e41" from="a41" to="b41" priority="-1">
        <lane id="e41_0" index="0" speed="50.00" length="17700.00" shape="0.00,408.40 17700.00,408.40"/>
    </edge>
    <edge id="e42" from="a42" to="b42" priority="-1">
        <lane id="e42_0" index="0" speed="50.00" length="17700.00" shape="0.00,418.40 17700.00,418.40"/>
    </edge>
    <edge id="e43" from="a43" to="b43" priority="-1">
        <lane id="e43_0" index="0" speed="50.00" length="17700.00" shape="0.00,428.40 17700.00,428.40"/>
    </edge>
    <edge id="e44" from="a44" to="b44" priority="-1">
        <lane id="e44_0" index="0" speed="50.00" length="17700.00" shape="0.00,438.40 17700.00,438.40"/>
    </edge>
    <edge id="e45" from="a45" to="b45" priority="-1">
        <lane id="e45_0" index="0" speed="50.00" length="17700.00" shape="0.00,448.40 17700.00,448.40"/>
    </edge>
    <edge id="e46" from="a46" to="b46" priority="-1">
        <lane id="e46_0" index="0" speed="50.00" length="17700.00" shape="0.00,458.40 17700.00,458.40"/>
    </edge>
    <edge id="e47" from="a47" to="b47" priority="-1">
        <lane id="e47_0" index="0" speed="50.00" length="17700.00" shape="0.00,468.40 17700.00,468.40"/>
    </edge>
    <edge id="e48" from="a48" to="b48" priority="-1">
        <lane id="e48_0" index="0" speed="50.00" length="17700.00" shape="0.00,478.40 17700.00,478.40"/>
    </edge>
    <edge id="e49" from="a49" to="b49" priority="-1">
        <lane id="e49_0" index="0" speed="50.00" length="17700.00" shape="0.00,488.40 17700.00,488.40"/>
    </edge>
    <edge id="e5" from="a5" to="b5" priority="-1">
        <lane id="e5_0" index="0" speed="50.00" length="17700.00" shape="0.00,48.40 17700.00,48.40"/>
    </edge>
    <edge id="e50" from="a50" to="b50" priority="-1">
        <lane id="e50_0" index="0" speed="50.00" length="17700.00" shape="0.00,498.40 17700.00,498.40"/>
    </edge>
    <edge id="e51" from="a51" to="b51" priority="-1">
        <lane id="e51_0" index="0" speed="50.00" length="17700.00" shape="0.00,508.40 17700.00,508.40"/>
    </edge>
    <edge id="e52" from="a52" to="b52" priority="-1">
        <lane id="e52_0" index="0" speed="50.00" length="17700.00" shape="0.00,518.40 17700.00,518.40"/>
    </edge>
    <edge id="e53" from="a53" to="b53" priority="-1">
        <lane id="e53_0" index="0" speed="50.00" length="17700.00" shape="0.00,528.40 17700.00,528.40"/>
    </edge>
    <edge id="e54" from="a54" to="b54" priority="-1">
        <lane id="e54_0" index="0" speed="50.00" length="17700.00" shape="0.00,538.40 17700.00,538.40"/>
    </edge>
    <edge id="e55" from="a55" to="b55" priority="-1">
        <lane id="e55_0" index="0" speed="50.00" length="17700.00" shape="0.00,548.40 17700.00,548.40"/>
    </edge>
    <edge id="e56" from="a56" to="b56" priority="-1">
        <lane id="e56_0" index="0" speed="50.00" length="17700.00" shape="0.00,558.40 17700.00,558.40"/>
    </edge>
    <edge id="e57" from="a57" to="b57" priority="-1">
        <lane id="e57_0" index="0" speed="50.00" length="17700.00" shape="0.00,568.40 17700.00,568.40"/>
    </edge>
    <edge id="e58" from="a58" to="b58" priority="-1">
        <lane id="e58_0" index="0" speed="50.00" length="17700.00" shape="0.00,578.40 17700.00,578.40"/>
    </edge>
    <edge id="e59" from="a59" to="b59" priority="-1">
        <lane id="e59_0" index="0" speed="50.00" length="17700.00" shape="0.00,588.40 17700.00,588.40"/>
    </edge>
    <edge id="e6" from="a6" to="b6" priority="-1">
        <lane id="e6_0" index="0" speed="50.00" length="17700.00" shape="0.00,58.40 17700.00,58.40"/>
    </edge>
    <edge id="e60" from="a60" to="b60" priority="-1">
        <lane id="e60_0" index="0" speed="50.00" length="17700.00" shape="0.00,598.40 17700.00,598.40"/>
    </edge>
    <edge id="e61" from="a61" to="b61" priority="-1">
        <lane id="e61_0" index="0" speed="50.00" length="17700.00" shape="0.00,608.40 17700.00,608.40"/>
    </edge>
    <edge id="e62" from="a62" to="b62" priority="-1">
        <lane id="e62_0" index="0" speed="50.00" length="17700.00" shape="0.00,618.40 17700.00,618.40"/>
    </edge>
    <edge id="e63" from="a63" to="b63" priority="-1">
        <lane id="e63_0" index="0" speed="50.00" length="17700.00" shape="0.00,628.40 17700.00,628.40"/>
    </edge>
    <edge id="e64" from="a64" to="b64" priority="-1">
        <lane id="e64_0" index="0" speed="50.00" length="17700.00" shape="0.00,638.40 17700.00,638.40"/>
    </edge>
    <edge id="e65" from="a65" to="b65" priority="-1">
        <lane id="e65_0" index="0" speed="50.00" length="17700.00" shape="0.00,648.40 17700.00,648.40"/>
    </edge>
    <edge id="e66" from="a66" to="b66" priority="-1">
        <lane id="e66_0" index="0" speed="50.00" length="17700.00" shape="0.00,658.40 17700.00,658.40"/>
    </edge>
    <edge id="e67" from="a67" to="b67" priority="-1">
        <lane id="e67_0" index="0" speed="50.00" length="17700.00" shape="0.00,668.40 17700.00,668.40"/>
    </edge>
    <edge id="e68" from="a68" to="b68" priority="-1">
        <lane id="e68_0" index="0" speed="50.00" length="17700.00" shape="0.00,678.40 17700.00,678.40"/>
    </edge>
    <edge id="e69" from="a69" to="b69" priority="-1">
        <lane id="e69_0" index="0" speed="50.00" length="17700.00" shape="0.00,688.40 17700.00,688.40"/>
    </edge>
    <edge id="e7" from="a7" to="b7" priority="-1">
        <lane id="e7_0" index="0" speed="50.00" length="17700.00" shape="0.00,68.40 17700.00,68.40"/>
    </edge>
    <edge id="e70" from="a70" to="b70" priority="-1">
        <lane id="e70_0" index="0" speed="50.00" length="17700.00" shape="0.00,698.40 17700.00,698.40"/>
    </edge>
    <edge id="e71" from="a71" to="b71" priority="-1">
        <lane id="e71_0" index="0" speed="50.00" length="17700.00" shape="0.00,708.40 17700.00,708.40"/>
    </edge>
    <edge id="e72" from="a72" to="b72" priority="-1">
        <lane id="e72_0" index="0" speed="50.00" length="17700.00" shape="0.00,718.40 17700.00,718.40"/>
    </edge>
    <edge id="e73" from="a73" to="b73" priority="-1">
        <lane id="e73_0" index="0" speed="50.00" length="17700.00" shape="0.00,728.40 17700.00,728.40"/>
    </edge>
    <edge id="e74" from="a74" to="b74" priority="-1">
        <lane id="e74_0" index="0" speed="50.00" length="17700.00" shape="0.00,738.40 17700.00,738.40"/>
    </edge>
    <edge id="e75" from="a75" to="b75" priority="-1">
        <lane id="e75_0" index="0" speed="50.00" length="17700.00" shape="0.00,748.40 17700.00,748.40"/>
    </edge>
    <edge id="e76" from="a76" to="b76" priority="-1">
        <lane id="e76_0" index="0" speed="50.00" length="17700.00" shape="0.00,758.40 17700.00,758.40"/>
    </edge>
    <edge id="e77" from="a77" to="b77" priority="-1">
        <lane id="e77_0" index="0" speed="50.00" length="17700.00" shape="0.00,768.40 17700.00,768.40"/>
    </edge>
    <edge id="e78" from="a78" to="b78" priority="-1">
        <lane id="e78_0" index="0" speed="50.00" length="17700.00" shape="0.00,778.40 17700.00,778.40"/>
    </edge>
    <edge id="e79" from="a79" to="b79" priority="-1">
        <lane id="e79_0" index="0" speed="50.00" length="17700.00" shape="0.00,788.40 17700.00,788.40"/>
    </edge>
    <edge id="e8" from="a8" to="b8" priority="-1">
        <lane id="e8_0" index="0" speed="50.00" length="17700.00" shape="0.00,78.40 17700.00,78.40"/>
    </edge>
    <edge id="e80" from="a80" to="b80" priority="-1">
        <lane id="e80_0" index="0" speed="50.00" length="17700.00" shape="0.00,798.40 17700.00,798.40"/>
    </edge>
    <edge id="e81" from="a81" to="b81" priority="-1">
        <lane id="e81_0" index="0" speed="50.00" length="17700.00" shape="0.00,808.40 17700.00,808.40"/>
    </edge>
    <edge id="e82" from="a82" to="b82" priority="-1">
        <lane id="e82_0" index="0" speed="50.00" length="17700.00" shape="0.00,818.40 17700.00,818.40"/>
    </edge>
    <edge id="e83" from="a83" to="b83" priority="-1">
        <lane id="e83_0" index="0" speed="50.00" length="17700.00" shape="0.00,828.40 17700.00,828.40"/>
    </edge>
    <edge id="e84" from="a84" to="b84" priority="-1">
        <lane id="e84_0" index="0" speed="50.00" length="17700.00" shape="0.00,838.40 17700.00,838.40"/>
    </edge>
    <edge id="e85" from="a85" to="b85" priority="-1">
        <lane id="e85_0" index="0" speed="50.00" length="17700.00" shape="0.00,848.40 17700.00,848.40"/>
    </edge>
    <edge id="e86" from="a86" to="b86" priority="-1">
        <lane id="e86_0" index="0" speed="50.00" length="17700.00" shape="0.00,858.40 17700.00,858.40"/>
    </edge>
    <edge id="e87" from="a87" to="b87" priority="-1">
        <lane id="e87_0" index="0" speed="50.00" length="17700.00" shape="0.00,868.40 17700.00,868.40"/>
    </edge>
    <edge id="e88" from="a88" to="b88" priority="-1">
        <lane id="e88_0" index="0" speed="50.00" length="17700.00" shape="0.00,878.40 17700.00,878.40"/>
    </edge>
    <edge id="e89" from="a89" to="b89" priority="-1">
        <lane id="e89_0" index="0" speed="50.00" length="17700.00" shape="0.00,888.40 17700.00,888.40"/>
    </edge>
    <edge id="e9" from="a9" to="b9" priority="-1">
        <lane id="e9_0" index="0" speed="50.00" length="17700.00" shape="0.00,88.40 17700.00,88.40"/>
    </edge>
    <edge id="e90" from="a90" to="b90" priority="-1">
        <lane id="e90_0" index="0" speed="50.00" length="17700.00" shape="0.00,898.40 17700.00,898.40"/>
    </edge>
    <edge id="e91" from="a91" to="b91" priority="-1">
        <lane id="e91_0" index="0" speed="50.00" length="17700.00" shape="0.00,908.40 17700.00,908.40"/>
    </edge>
    <edge id="e92" from="a92" to="b92" priority="-1">
        <lane id="e92_0" index="0" speed="50.00" length="17700.00" shape="0.00,918.40 17700.00,918.40"/>
    </edge>
    <edge id="e93" from="a93" to="b93" priority="-1">
        <lane id="e93_0" index="0" speed="50.00" length="17700.00" shape="0.00,928.40 17700.00,928.40"/>
    </edge>
    <edge id="e94" from="a94" to="b94" priority="-1">
        <lane id="e94_0" index="0" speed="50.00" length="17700.00" shape="0.00,938.40 17700.00,938.40"/>
    </edge>
    <edge id="e95" from="a95" to="b95" priority="-1">
        <lane id="e95_0" index="0" speed="50.00" length="17700.00" shape="0.00,948.40 17700.00,948.40"/>
    </edge>
    <edge id="e96" from="a96" to="b96" priority="-1">
        <lane id="e96_0" index="0" speed="50.00" length="17700.00" shape="0.00,958.40 17700.00,958.40"/>
    </edge>
    <edge id="e97" from="a97" to="b97" priority="-1">
        <lane id="e97_0" index="0" speed="50.00" length="17700.00" shape="0.00,968.40 17700.00,968.40"/>
    </edge>
    <edge id="e98" from="a98" to="b98" priority="-1">
        <lane id="e98_0" index="0" speed="50.00" length="17700.00" shape="0.00,978.40 17700.00,978.40"/>
    </edge>
    <edge id="e99" from="a99" to="b99" priority="-1">
        <lane id="e99_0" index="0" speed="50.00" length="17700.00" shape="0.00,988.40 17700.00,988.40"/>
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
    <junction id="a40" type="dead_end" x="0.00" y="400.00" incLanes="" intLanes="" shape="0.00,400.00 0.00,396.80"/>
    <junction id="a41" type="dead_end" x="0.00" y="410.00" incLanes="" intLanes="" shape="0.00,410.00 0.00,406.80"/>
    <junction id="a42" type="dead_end" x="0.00" y="420.00" incLanes="" intLanes="" shape="0.00,420.00 0.00,416.80"/>
    <junction id="a43" type="dead_end" x="0.00" y="430.00" incLanes="" intLanes="" shape="0.00,430.00 0.00,426.80"/>
    <junction id="a44" type="dead_end" x="0.00" y="440.00" incLanes="" intLanes="" shape="0.00,440.00 0.00,436.80"/>
    <junction id="a45" type="dead_end" x="0.00" y="450.00" incLanes="" intLanes="" shape="0.00,450.00 0.00,446.80"/>
    <junction id="a46" type="dead_end" x="0.00" y="460.00" incLanes="" intLanes="" shape="0.00,460.00 0.00,456.80"/>
    <junction id="a47" type="dead_end" x="0.00" y="470.00" incLanes="" intLanes="" shape="0.00,470.00 0.00,466.80"/>
    <junction id="a48" type="dead_end" x="0.00" y="480.00" incLanes="" intLanes="" shape="0.00,480.00 0.00,476.80"/>
    <junction id="a49" type="dead_end" x="0.00" y="490.00" incLanes="" intLanes="" shape="0.00,490.00 0.00,486.80"/>
    <junction id="a5" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="a50" type="dead_end" x="0.00" y="500.00" incLanes="" intLanes="" shape="0.00,500.00 0.00,496.80"/>
    <junction id="a51" type="dead_end" x="0.00" y="510.00" incLanes="" intLanes="" shape="0.00,510.00 0.00,506.80"/>
    <junction id="a52" type="dead_end" x="0.00" y="520.00" incLanes="" intLanes="" shape="0.00,520.00 0.00,516.80"/>
    <junction id="a53" type="dead_end" x="0.00" y="530.00" incLanes="" intLanes="" shape="0.00,530.00 0.00,526.80"/>
    <junction id="a54" type="dead_end" x="0.00" y="540.00" incLanes="" intLanes="" shape="0.00,540.00 0.00,536.80"/>
    <junction id="a55" type="dead_end" x="0.00" y="550.00" incLanes="" intLanes="" shape="0.00,550.00 0.00,546.80"/>
    <junction id="a56" type="dead_end" x="0.00" y="560.00" incLanes="" intLanes="" shape="0.00,560.00 0.00,556.80"/>
    <junction id="a57" type="dead_end" x="0.00" y="570.00" incLanes="" intLanes="" shape="0.00,570.00 0.00,566.80"/>
    <junction id="a58" type="dead_end" x="0.00" y="580.00" incLanes="" intLanes="" shape="0.00,580.00 0.00,576.80"/>
    <junction id="a59" type="dead_end" x="0.00" y="590.00" incLanes="" intLanes="" shape="0.00,590.00 0.00,586.80"/>
    <junction id="a6" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,56.80"/>
    <junction id="a60" type="dead_end" x="0.00" y="600.00" incLanes="" intLanes="" shape="0.00,600.00 0.00,596.80"/>
    <junction id="a61" type="dead_end" x="0.00" y="610.00" incLanes="" intLanes="" shape="0.00,610.00 0.00,606.80"/>
    <junction id="a62" type="dead_end" x="0.00" y="620.00" incLanes="" intLanes="" shape="0.00,620.00 0.00,616.80"/>
    <junction id="a63" type="dead_end" x="0.00" y="630.00" incLanes="" intLanes="" shape="0.00,630.00 0.00,626.80"/>
    <junction id="a64" type="dead_end" x="0.00" y="640.00" incLanes="" intLanes="" shape="0.00,640.00 0.00,636.80"/>
    <junction id="a65" type="dead_end" x="0.00" y="650.00" incLanes="" intLanes="" shape="0.00,650.00 0.00,646.80"/>
    <junction id="a66" type="dead_end" x="0.00" y="660.00" incLanes="" intLanes="" shape="0.00,660.00 0.00,656.80"/>
    <junction id="a67" type="dead_end" x="0.00" y="670.00" incLanes="" intLanes="" shape="0.00,670.00 0.00,666.80"/>
    <junction id="a68" type="dead_end" x="0.00" y="680.00" incLanes="" intLanes="" shape="0.00,680.00 0.00,676.80"/>
    <junction id="a69" type="dead_end" x="0.00" y="690.00" incLanes="" intLanes="" shape="0.00,690.00 0.00,686.80"/>
    <junction id="a7" type="dead_end" x="0.00" y="70.00" incLanes="" intLanes="" shape="0.00,70.00 0.00,66.80"/>
    <junction id="a70" type="dead_end" x="0.00" y="700.00" incLanes="" intLanes="" shape="0.00,700.00 0.00,696.80"/>
    <junction id="a71" type="dead_end" x="0.00" y="710.00" incLanes="" intLanes="" shape="0.00,710.00 0.00,706.80"/>
    <junction id="a72" type="dead_end" x="0.00" y="720.00" incLanes="" intLanes="" shape="0.00,720.00 0.00,716.80"/>
    <junction id="a73" type="dead_end" x="0.00" y="730.00" incLanes="" intLanes="" shape="0.00,730.00 0.00,726.80"/>
    <junction id="a74" type="dead_end" x="0.00" y="740.00" incLanes="" intLanes="" shape="0.00,740.00 0.00,736.80"/>
    <junction id="a75" type="dead_end" x="0.00" y="750.00" incLanes="" intLanes="" shape="0.00,750.00 0.00,746.80"/>
    <junction id="a76" type="dead_end" x="0.00" y="760.00" incLanes="" intLanes="" shape="0.00,760.00 0.00,756.80"/>
    <junction id="a77" type="dead_end" x="0.00" y="770.00" incLanes="" intLanes="" shape="0.00,770.00 0.00,766.80"/>
    <junction id="a78" type="dead_end" x="0.00" y="780.00" incLanes="" intLanes="" shape="0.00,780.00 0.00,776.80"/>
    <junction id="a79" type="dead_end" x="0.00" y="790.00" incLanes="" intLanes="" shape="0.00,790.00 0.00,786.80"/>
    <junction id="a8" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,76.80"/>
    <junction id="a80" type="dead_end" x="0.00" y="800.00" incLanes="" intLanes="" shape="0.00,800.00 0.00,796.80"/>
    <junction id="a81" type="dead_end" x="0.00" y="810.00" incLanes="" intLanes="" shape="0.00,810.00 0.00,806.80"/>
    <junction id="a82" type="dead_end" x="0.00" y="820.00" incLanes="" intLanes="" shape="0.00,820.00 0.00,816.80"/>
    <junction id="a83" type="dead_end" x="0.00" y="830.00" incLanes="" intLanes="" shape="0.00,830.00 0.00,826.80"/>
    <junction id="a84" type="dead_end" x="0.00" y="840.00" incLanes="" intLanes="" shape="0.00,840.00 0.00,836.80"/>
    <junction id="a85" type="dead_end" x="0.00" y="850.00" incLanes="" intLanes="" shape="0.00,850.00 0.00,846.80"/>
    <junction id="a86" type="dead_end" x="0.00" y="860.00" incLanes="" intLanes="" shape="0.00,860.00 0.00,856.80"/>
    <junction id="a87" type="dead_end" x="0.00" y="870.00" incLanes="" intLanes="" shape="0.00,870.00 0.00,866.80"/>
    <junction id="a88" type="dead_end" x="0.00" y="880.00" incLanes="" intLanes="" shape="0.00,880.00 0.00,876.80"/>
    <junction id="a89" type="dead_end" x="0.00" y="890.00" incLanes="" intLanes="" shape="0.00,890.00 0.00,886.80"/>
    <junction id="a9" type="dead_end" x="0.00" y="90.00" incLanes="" intLanes="" shape="0.00,90.00 0.00,86.80"/>
    <junction id="a90" type="dead_end" x="0.00" y="900.00" incLanes="" intLanes="" shape="0.00,900.00 0.00,896.80"/>
    <junction id="a91" type="dead_end" x="0.00" y="910.00" incLanes="" intLanes="" shape="0.00,910.00 0.00,906.80"/>
    <junction id="a92" type="dead_end" x="0.00" y="920.00" incLanes="" intLanes="" shape="0.00,920.00 0.00,916.80"/>
    <junction id="a93" type="dead_end" x="0.00" y="930.00" incLanes="" intLanes="" shape="0.00,930.00 0.00,926.80"/>
    <junction id="a94" type="dead_end" x="0.00" y="940.00" incLanes="" intLanes="" shape="0.00,940.00 0.00,936.80"/>
    <junction id="a95" type="dead_end" x="0.00" y="950.00" incLanes="" intLanes="" shape="0.00,950.00 0.00,946.80"/>
    <junction id="a96" type="dead_end" x="0.00" y="960.00" incLanes="" intLanes="" shape="0.00,960.00 0.00,956.80"/>
    <junction id="a97" type="dead_end" x="0.00" y="970.00" incLanes="" intLanes="" shape="0.00,970.00 0.00,966.80"/>
    <junction id="a98" type="dead_end" x="0.00" y="980.00" incLanes="" intLanes="" shape="0.00,980.00 0.00,976.80"/>
    <junction id="a99" type="dead_end" x="0.00" y="990.00" incLanes="" intLanes="" shape="0.00,990.00 0.00,986.80"/>
    <junction id="b0" type="dead_end" x="17700.00" y="0.00" incLanes="e0_0" intLanes="" shape="17700.00,-3.20 17700.00,0.00"/>
    <junction id="b1" type="dead_end" x="17700.00" y="10.00" incLanes="e1_0" intLanes="" shape="17700.00,6.80 17700.00,10.00"/>
    <junction id="b10" type="dead_end" x="17700.00" y="100.00" incLanes="e10_0" intLanes="" shape="17700.00,96.80 17700.00,100.00"/>
    <junction id="b11" type="dead_end" x="17700.00" y="110.00" incLanes="e11_0" intLanes="" shape="17700.00,106.80 17700.00,110.00"/>
    <junction id="b12" type="dead_end" x="17700.00" y="120.00" incLanes="e12_0" intLanes="" shape="17700.00,116.80 17700.00,120.00"/>
    <junction id="b13" type="dead_end" x="17700.00" y="130.00" incLanes="e13_0" intLanes="" shape="17700.00,126.80 17700.00,130.00"/>
    <junction id="b14" type="dead_end" x="17700.00" y="140.00" incLanes="e14_0" intLanes="" shape="17700.00,136.80 17700.00,140.00"/>
    <junction id="b15" type="dead_end" x="17700.00" y="150.00" incLanes="e15_0" intLanes="" shape="17700.00,146.80 17700.00,150.00"/>
    <junction id="b16" type="dead_end" x="17700.00" y="160.00" incLanes="e16_0" intLanes="" shape="17700.00,156.80 17700.00,160.00"/>
    <junction id="b17" type="dead_end" x="17700.00" y="170.00" incLanes="e17_0" intLanes="" shape="17700.00,166.80 17700.00,170.00"/>
    <junction id="b18" type="dead_end" x="17700.00" y="180.00" incLanes="e18_0" intLanes="" shape="17700.00,176.80 17700.00,180.00"/>
    <junction id="b19" type="dead_end" x="17700.00" y="190.00" incLanes="e19_0" intLanes="" shape="17700.00,186.80 17700.00,190.00"/>
    <junction id="b2" type="dead_end" x="17700.00" y="20.00" incLanes="e2_0" intLanes="" shape="17700.00,16.80 17700.00,20.00"/>
    <junction id="b20" type="dead_end" x="17700.00" y="200.00" incLanes="e20_0" intLanes="" shape="17700.00,196.80 17700.00,200.00"/>
    <junction id="b21" type="dead_end" x="17700.00" y="210.00" incLanes="e21_0" intLanes="" shape="17700.00,206.80 17700.00,210.00"/>
    <junction id="b22" type="dead_end" x="17700.00" y="220.00" incLanes="e22_0" intLanes="" shape="17700.00,216.80 17700.00,220.00"/>
    <junction id="b23" type="dead_end" x="17700.00" y="230.00" incLanes="e23_0" intLanes="" shape="17700.00,226.80 17700.00,230.00"/>
    <junction id="b24" type="dead_end" x="17700.00" y="240.00" incLanes="e24_0" intLanes="" shape="17700.00,236.80 17700.00,240.00"/>
    <junction id="b25" type="dead_end" x="17700.00" y="250.00" incLanes="e25_0" intLanes="" shape="17700.00,246.80 17700.00,250.00"/>
    <junction id="b26" type="dead_end" x="17700.00" y="260.00" incLanes="e26_0" intLanes="" shape="17700.00,256.80 17700.00,260.00"/>
    <junction id="b27" type="dead_end" x="17700.00" y="270.00" incLanes="e27_0" intLanes="" shape="17700.00,266.80 17700.00,270.00"/>
    <junction id="b28" type="dead_end" x="17700.00" y="280.00" incLanes="e28_0" intLanes="" shape="17700.00,276.80 17700.00,280.00"/>
    <junction id="b29" type="dead_end" x="17700.00" y="290.00" incLanes="e29_0" intLanes="" shape="17700.00,286.80 17700.00,290.00"/>
    <junction id="b3" type="dead_end" x="17700.00" y="30.00" incLanes="e3_0" intLanes="" shape="17700.00,26.80 17700.00,30.00"/>
    <junction id="b30" type="dead_end" x="17700.00" y="300.00" incLanes="e30_0" intLanes="" shape="17700.00,296.80 17700.00,300.00"/>
    <junction id="b31" type="dead_end" x="17700.00" y="310.00" incLanes="e31_0" intLanes="" shape="17700.00,306.80 17700.00,310.00"/>
    <junction id="b32" type="dead_end" x="17700.00" y="320.00" incLanes="e32_0" intLanes="" shape="17700.00,316.80 17700.00,320.00"/>
    <junction id="b33" type="dead_end" x="17700.00" y="330.00" incLanes="e33_0" intLanes="" shape="17700.00,326.80 17700.00,330.00"/>
    <junction id="b34" type="dead_end" x="17700.00" y="340.00" incLanes="e34_0" intLanes="" shape="17700.00,336.80 17700.00,340.00"/>
    <junction id="b35" type="dead_end" x="17700.00" y="350.00" incLanes="e35_0" intLanes="" shape="17700.00,346.80 17700.00,350.00"/>
    <junction id="b36" type="dead_end" x="17700.00" y="360.00" incLanes="e36_0" intLanes="" shape="17700.00,356.80 17700.00,360.00"/>
    <junction id="b37" type="dead_end" x="17700.00" y="370.00" incLanes="e37_0" intLanes="" shape="17700.00,366.80 17700.00,370.00"/>
    <junction id="b38" type="dead_end" x="17700.00" y="380.00" incLanes="e38_0" intLanes="" shape="17700.00,376.80 17700.00,380.00"/>
    <junction id="b39" type="dead_end" x="17700.00" y="390.00" incLanes="e39_0" intLanes="" shape="17700.00,386.80 17700.00,390.00"/>
    <junction id="b4" type="dead_end" x="17700.00" y="40.00" incLanes="e4_0" intLanes="" shape="17700.00,36.80 17700.00,40.00"/>
    <junction id="b40" type="dead_end" x="17700.00" y="400.00" incLanes="e40_0" intLanes="" shape="17700.00,396.80 17700.00,400.00"/>
    <junction id="b41" type="dead_end" x="17700.00" y="410.00" incLanes="e41_0" intLanes="" shape="17700.00,406.80 17700.00,410.00"/>
    <junction id="b42" type="dead_end" x="17700.00" y="420.00" incLanes="e42_0" intLanes="" shape="17700.00,416.80 17700.00,420.00"/>
    <junction id="b43" type="dead_end" x="17700.00" y="430.00" incLanes="e43_0" intLanes="" shape="17700.00,426.80 17700.00,430.00"/>
    <junction id="b44" type="dead_end" x="17700.00" y="440.00" incLanes="e44_0" intLanes="" shape="17700.00,436.80 17700.00,440.00"/>
    <junction id="b45" type="dead_end" x="17700.00" y="450.00" incLanes="e45_0" intLanes="" shape="17700.00,446.80 17700.00,450.00"/>
    <junction id="b46" type="dead_end" x="17700.00" y="460.00" incLanes="e46_0" intLanes="" shape="17700.00,456.80 17700.00,460.00"/>
    <junction id="b47" type="dead_end" x="17700.00" y="470.00" incLanes="e47_0" intLanes="" shape="17700.00,466.80 17700.00,470.00"/>
    <junction id="b48" type="dead_end" x="17700.00" y="480.00" incLanes="e48_0" intLanes="" shape="17700.00,476.80 17700.00,480.00"/>
    <junction id="b49" type="dead_end" x="17700.00" y="490.00" incLanes="e49_0" intLanes="" shape="17700.00,486.80 17700.00,490.00"/>
    <junction id="b5" type="dead_end" x="17700.00" y="50.00" incLanes="e5_0" intLanes="" shape="17700.00,46.80 17700.00,50.00"/>
    <junction id="b50" type="dead_end" x="17700.00" y="500.00" incLanes="e50_0" intLanes="" shape="17700.00,496.80 17700.00,500.00"/>
    <junction id="b51" type="dead_end" x="17700.00" y="510.00" incLanes="e51_0" intLanes="" shape="17700.00,506.80 17700.00,510.00"/>
    <junction id="b52" type="dead_end" x="17700.00" y="520.00" incLanes="e52_0" intLanes="" shape="17700.00,516.80 17700.00,520.00"/>
    <junction id="b53" type="dead_end" x="17700.00" y="530.00" incLanes="e53_0" intLanes="" shape="17700.00,526.80 17700.00,530.00"/>
    <junction id="b54" type="dead_end" x="17700.00" y="540.00" incLanes="e54_0" intLanes="" shape="17700.00,536.80 17700.00,540.00"/>
    <junction id="b55" type="dead_end" x="17700.00" y="550.00" incLanes="e55_0" intLanes="" shape="17700.00,546.80 17700.00,550.00"/>
    <junction id="b56" type="dead_end" x="17700.00" y="560.00" incLanes="e56_0" intLanes="" shape="17700.00,556.80 17700.00,560.00"/>
    <junction id="b57" type="dead_end" x="17700.00" y="570.00" incLanes="e57_0" intLanes="" shape="17700.00,566.80 17700.00,570.00"/>
    <junction id="b58" type="dead_end" x="17700.00" y="580.00" incLanes="e58_0" intLanes="" shape="17700.00,576.80 17700.00,580.00"/>
    <junction id="b59" type="dead_end" x="17700.00" y="590.00" incLanes="e59_0" intLanes="" shape="17700.00,586.80 17700.00,590.00"/>
    <junction id="b6" type="dead_end" x="17700.00" y="60.00" incLanes="e6_0" intLanes="" shape="17700.00,56.80 17700.00,60.00"/>
    <junction id="b60" type="dead_end" x="17700.00" y="600.00" incLanes="e60_0" intLanes="" shape="17700.00,596.80 17700.00,600.00"/>
    <junction id="b61" type="dead_end" x="17700.00" y="610.00" incLanes="e61_0" intLanes="" shape="17700.00,606.80 17700.00,610.00"/>
    <junction id="b62" type="dead_end" x="17700.00" y="620.00" incLanes="e62_0" intLanes="" shape="17700.00,616.80 17700.00,620.00"/>
    <junction id="b63" type="dead_end" x="17700.00" y="630.00" incLanes="e63_0" intLanes="" shape="17700.00,626.80 17700.00,630.00"/>
    <junction id="b64" type="dead_end" x="17700.00" y="640.00" incLanes="e64_0" intLanes="" shape="17700.00,636.80 17700.00,640.00"/>
    <junction id="b65" type="dead_end" x="17700.00" y="650.00" incLanes="e65_0" intLanes="" shape="17700.00,646.80 17700.00,650.00"/>
    <junction id="b66" type="dead_end" x="17700.00" y="660.00" incLanes="e66_0" intLanes="" shape="17700.00,656.80 17700.00,660.00"/>
    <junction id="b67" type="dead_end" x="17700.00" y="670.00" incLanes="e67_0" intLanes="" shape="17700.00,666.80 17700.00,670.00"/>
    <junction id="b68" type="dead_end" x="17700.00" y="680.00" incLanes="e68_0" intLanes="" shape="17700.00,676.80 17700.00,680.00"/>
    <junction id="b69" type="dead_end" x="17700.00" y="690.00" incLanes="e69_0" intLanes="" shape="17700.00,686.80 17700.00,690.00"/>
    <junction id="b7" type="dead_end" x="17700.00" y="70.00" incLanes="e7_0" intLanes="" shape="17700.00,66.80 17700.00,70.00"/>
    <junction id="b70" type="dead_end" x="17700.00" y="700.00" incLanes="e70_0" intLanes="" shape="17700.00,696.80 17700.00,700.00"/>
    <junction id="b71" type="dead_end" x="17700.00" y="710.00" incLanes="e71_0" intLanes="" shape="17700.00,706.80 17700.00,710.00"/>
    <junction id="b72" type="dead_end" x="17700.00" y="720.00" incLanes="e72_0" intLanes="" shape="17700.00,716.80 17700.00,720.00"/>
    <junction id="b73" type="dead_end" x="17700.00" y="730.00" incLanes="e73_0" intLanes="" shape="17700.00,726.80 17700.00,730.00"/>
    <junction id="b74" type="dead_end" x="17700.00" y="740.00" incLanes="e74_0" intLanes="" shape="17700.00,736.80 17700.00,740.00"/>
    <junction id="b75" type="dead_end" x="17700.00" y="750.00" incLanes="e75_0" intLanes="" shape="17700.00,746.80 17700.00,750.00"/>
    <junction id="b76" type="dead_end" x="17700.00" y="760.00" incLanes="e76_0" intLanes="" shape="17700.00,756.80 17700.00,760.00"/>
    <junction id="b77" type="dead_end" x="17700.00" y="770.00" incLanes="e77_0" intLanes="" shape="17700.00,766.80 17700.00,770.00"/>
    <junction id="b78" type="dead_end" x="17700.00" y="780.00" incLanes="e78_0" intLanes="" shape="17700.00,776.80 17700.00,780.00"/>
    <junction id="b79" type="dead_end" x="17700.00" y="790.00" incLanes="e79_0" intLanes="" shape="17700.00,786.80 17700.00,790.00"/>
    <junction id="b8" type="dead_end" x="17700.00" y="80.00" incLanes="e8_0" intLanes="" shape="17700.00,76.80 17700.00,80.00"/>
    <junction id="b80" type="dead_end" x="17700.00" y="800.00" incLanes="e80_0" intLanes="" shape="17700.00,796.80 17700.00,800.00"/>
    <junction id="b81" type="dead_end" x="17700.00" y="810.00" incLanes="e81_0" intLanes="" shape="17700.00,806.80 17700.00,810.00"/>
    <junction id="b82" type="dead_end" x="17700.00" y="820.00" incLanes="e82_0" intLanes="" shape="17700.00,816.80 17700.00,820.00"/>
    <junction id="b83" type="dead_end" x="17700.00" y="830.00" incLanes="e83_0" intLanes="" shape="17700.00,826.80 17700.00,830.00"/>
    <junction id="b84" type="dead_end" x="17700.00" y="840.00" incLanes="e84_0" intLanes="" shape="17700.00,836.80 17700.00,840.00"/>
    <junction id="b85" type="dead_end" x="17700.00" y="850.00" incLanes="e85_0" intLanes="" shape="17700.00,846.80 17700.00,850.00"/>
    <junction id="b86" type="dead_end" x="17700.00" y="860.00" incLanes="e86_0" intLanes="" shape="17700.00,856.80 17700.00,860.00"/>
    <junction id="b87" type="dead_end" x="17700.00" y="870.00" incLanes="e87_0" intLanes="" shape="17700.00,866.80 17700.00,870.00"/>
    <junction id="b88" type="dead_end" x="17700.00" y="880.00" incLanes="e88_0" intLanes="" shape="17700.00,876.80 17700.00,880.00"/>
    <junction id="b89" type="dead_end" x="17700.00" y="890.00" incLanes="e89_0" intLanes="" shape="17700.00,886.80 17700.00,890.00"/>
    <junction id="b9" type="dead_end" x="17700.00" y="90.00" incLanes="e9_0" intLanes="" shape="17700.00,86.80 17700.00,90.00"/>
    <junction id="b90" type="dead_end" x="17700.00" y="900.00" incLanes="e90_0" intLanes="" shape="17700.00,896.80 17700.00,900.00"/>
    <junction id="b91" type="dead_end" x="17700.00" y="910.00" incLanes="e91_0" intLanes="" shape="17700.00,906.80 17700.00,910.00"/>
    <junction id="b92" type="dead_end" x="17700.00" y="920.00" incLanes="e92_0" intLanes="" shape="17700.00,916.80 17700.00,920.00"/>
    <junction id="b93" type="dead_end" x="17700.00" y="930.00" incLanes="e93_0" intLanes="" shape="17700.00,926.80 17700.00,930.00"/>
    <junction id="b94" type="dead_end" x="17700.00" y="940.00" incLanes="e94_0" intLanes="" shape="17700.00,936.80 17700.00,940.00"/>
    <junction id="b95" type="dead_end" x="17700.00" y="950.00" incLanes="e95_0" intLanes="" shape="17700.00,946.80 17700.00,950.00"/>
    <junction id="b96" type="dead_end" x="17700.00" y="960.00" incLanes="e96_0" intLanes="" shape="17700.00,956.80 17700.00,960.00"/>
    <junction id="b97" type="dead_end" x="17700.00" y="970.00" incLanes="e97_0" intLanes="" shape="17700.00,966.80 17700.00,970.00"/>
    <junction id="b98" type="dead_end" x="17700.00" y="980.00" incLanes="e98_0" intLanes="" shape="17700.00,976.80 17700.00,980.00"/>
    <junction id="b99" type="dead_end" x="17700.00" y="990.00" incLanes="e99_0" intLanes="" shape="17700.00,986.80 17700.00,990.00"/>

</net>
