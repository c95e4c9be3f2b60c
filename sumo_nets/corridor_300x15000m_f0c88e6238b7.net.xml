<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,15000.00,2990.00" origBoundary="0.00,0.00,15000.00,2990.00" projParameter="!"/>

    <edge id="e0" from="a0" to="b0" priority="-1">
        <lane id="e0_0" index="0" speed="50.00" length="15000.00" shape="0.00,-1.60 15000.00,-1.60"/>
    </edge>
    <edge id="e1" from="a1" to="b1" priority="-1">
        <lane id="e1_0" index="0" speed="50.00" length="15000.00" shape="0.00,8.40 15000.00,8.40"/>
    </edge>
    <edge id="e10" from="a10" to="b10" priority="-1">
        <lane id="e10_0" index="0" speed="50.00" length="15000.00" shape="0.00,98.40 15000.00,98.40"/>
    </edge>
    <edge id="e100" from="a100" to="b100" priority="-1">
        <lane id="e100_0" index="0" speed="50.00" length="15000.00" shape="0.00,998.40 15000.00,998.40"/>
    </edge>
    <edge id="e101" from="a101" to="b101" priority="-1">
        <lane id="e101_0" index="0" speed="50.00" length="15000.00" shape="0.00,1008.40 15000.00,1008.40"/>
    </edge>
    <edge id="e102" from="a102" to="b102" priority="-1">
        <lane id="e102_0" index="0" speed="50.00" length="15000.00" shape="0.00,1018.40 15000.00,1018.40"/>
    </edge>
    <edge id="e103" from="a103" to="b103" priority="-1">
        <lane id="e103_0" index="0" speed="50.00" length="15000.00" shape="0.00,1028.40 15000.00,1028.40"/>
    </edge>
    <edge id="e104" from="a104" to="b104" priority="-1">
        <lane id="e104_0" index="0" speed="50.00" length="15000.00" shape="0.00,1038.40 15000.00,1038.40"/>
    </edge>
    <edge id="e105" from="a105" to="b105" priority="-1">
        <lane id="e105_0" index="0" speed="50.00" length="15000.00" shape="0.00,1048.40 15000.00,1048.40"/>
    </edge>
    <edge id="e106" from="a106" to="b106" priority="-1">
        <lane id="e106_0" index="0" speed="50.00" length="15000.00" shape="0.00,1058.40 15000.00,1058.40"/>
    </edge>
    <edge id="e107" from="a107" to="b107" priority="-1">
        <lane id="e107_0" index="0" speed="50.00" length="15000.00" shape="0.00,1068.40 15000.00,1068.40"/>
    </edge>
    <edge id="e108" from="a108" to="b108" priority="-1">
        <lane id="e108_0" index="0" speed="50.00" length="15000.00" shape="0.00,1078.40 15000.00,1078.40"/>
    </edge>
    <edge id="e109" from="a109" to="b109" priority="-1">
        <lane id="e109_0" index="0" speed="50.00" length="15000.00" shape="0.00,1088.40 15000.00,1088.40"/>
    </edge>
    <edge id="e11" from="a11" to="b11" priority="-1">
        <lane id="e11_0" index="0" speed="50.00" length="15000.00" shape="0.00,108.40 15000.00,108.40"/>
    </edge>
    <edge id="e110" from="a110" to="b110" priority="-1">
        <lane id="e110_0" index="0" speed="50.00" length="15000.00" shape="0.00,1098.40 15000.00,1098.40"/>
    </edge>
    <edge id="e111" from="a111" to="b111" priority="-1">
        <lane id="e111_0" index="0" speed="50.00" length="15000.00" shape="0.00,1108.40 15000.00,1108.40"/>
    </edge>
    <edge id="e112" from="a112" to="b112" priority="-1">
        <lane id="e112_0" index="0" speed="50.00" length="15000.00" shape="0.00,1118.40 15000.00,1118.40"/>
    </edge>
    <edge id="e113" from="a113" to="b113" priority="-1">
        <lane id="e113_0" index="0" speed="50.00" length="15000.00" shape="0.00,1128.40 15000.00,1128.40"/>
    </edge>
    <edge id="e114" from="a114" to="b114" priority="-1">
        <lane id="e114_0" index="0" speed="50.00" length="15000.00" shape="0.00,1138.40 15000.00,1138.40"/>
    </edge>
    <edge id="e115" from="a115" to="b115" priority="-1">
        <lane id="e115_0" index="0" speed="50.00" length="15000.00" shape="0.00,1148.40 15000.00,1148.40"/>
    </edge>
    <edge id="e116" from="a116" to="b116" priority="-1">
        <lane id="e116_0" index="0" speed="50.00" length="15000.00" shape="0.00,1158.40 15000.00,1158.40"/>
    </edge>
    <edge id="e117" from="a117" to="b117" priority="-1">
        <lane id="e117_0" index="0" speed="50.00" length="15000.00" shape="0.00,1168.40 15000.00,1168.40"/>
    </edge>
    <edge id="e118" from="a118" to="b118" priority="-1">
        <lane id="e118_0" index="0" speed="50.00" length="15000.00" shape="0.00,1178.40 15000.00,1178.40"/>
    </edge>
    <edge id="e119" from="a119" to="b119" priority="-1">
        <lane id="e119_0" index="0" speed="50.00" length="15000.00" shape="0.00,1188.40 15000.00,1188.40"/>
    </edge>
    <edge id="e12" from="a12" to="b12" priority="-1">
        <lane id="e12_0" index="0" speed="50.00" length="15000.00" shape="0.00,118.40 15000.00,118.40"/>
    </edge>
    <edge id="e120" from="a120" to="b120" priority="-1">
        <lane id="e120_0" index="0" speed="50.00" length="15000.00" shape="0.00,1198.40 15000.00,1198.40"/>
    </edge>
    <edge id="e121" from="a121" to="b121" priority="-1">
        <lane id="e121_0" index="0" speed="50.00" length="15000.00" shape="0.00,1208.40 15000.00,1208.40"/>
    </edge>
    <edge id="e122" from="a122" to="b122" priority="-1">
        <lane id="e122_0" index="0" speed="50.00" length="15000.00" shape="0.00,1218.40 15000.00,1218.40"/>
    </edge>
    <edge id="e123" from="a123" to="b123" priority="-1">
        <lane id="e123_0" index="0" speed="50.00" length="15000.00" shape="0.00,1228.40 15000.00,1228.40"/>
    </edge>
    <edge id="e124" from="a124" to="b124" priority="-1">
        <lane id="e124_0" index="0" speed="50.00" length="15000.00" shape="0.00,1238.40 15000.00,1238.40"/>
    </edge>
    <edge id="e125" from="a125" to="b125" priority="-1">
        <lane id="e125_0" index="0" speed="50.00" length="15000.00" shape="0.00,1248.40 15000.00,1248.40"/>
    </edge>
    <edge id="e126" from="a126" to="b126" priority="-1">
        <lane id="e126_0" index="0" speed="50.00" length="15000.00" shape="0.00,1258.40 15000.00,1258.40"/>
    </edge>
    <edge id="e127" from="a127" to="b127" priority="-1">
        <lane id="e127_0" index="0" speed="50.00" length="15000.00" shape="0.00,1268.40 15000.00,1268.40"/>
    </edge>
    <edge id="e128" from="a128" to="b128" priority="-1">
        <lane id="e128_0" index="0" speed="50.00" length="15000.00" shape="0.00,1278.40 15000.00,1278.40"/>
    </edge>
    <edge id="e129" from="a129" to="b129" priority="-1">
        <lane id="e129_0" index="0" speed="50.00" length="15000.00" shape="0.00,1288.40 15000.00,1288.40"/>
    </edge>
    <edge id="e13" from="a13" to="b13" priority="-1">
        <lane id="e13_0" index="0" speed="50.00" length="15000.00" shape="0.00,128.40 15000.00,128.40"/>
    </edge>
    <edge id="e130" from="a130" to="b130" priority="-1">
        <lane id="e130_0" index="0" speed="50.00" length="15000.00" shape="0.00,1298.40 15000.00,1298.40"/>
    </edge>
    <edge id="e131" from="a131" to="b131" priority="-1">
        <lane id="e131_0" index="0" speed="50.00" length="15000.00" shape="0.00,1308.40 15000.00,1308.40"/>
    </edge>
    <edge id="e132" from="a132" to="b132" priority="-1">
        <lane id="e132_0" index="0" speed="50.00" length="15000.00" shape="0.00,1318.40 15000.00,1318.40"/>
    </edge>
    <edge id="e133" from="a133" to="b133" priority="-1">
        <lane id="e133_0" index="0" speed="50.00" length="15000.00" shape="0.00,1328.40 15000.00,1328.40"/>
    </edge>
    <edge id="e134" from="a134" to="b134" priority="-1">
        <lane id="e134_0" index="0" speed="50.00" length="15000.00" shape="0.00,1338.40 15000.00,1338.40"/>
    </edge>
    <edge id="e135" from="a135" to="b135" priority="-1">
        <lane id="e135_0" index="0" speed="50.00" length="15000.00" shape="0.00,1348.40 15000.00,1348.40"/>
    </edge>
    <edge id="e136" from="a136" to="b136" priority="-1">
        <lane id="e136_0" index="0" speed="50.00" length="15000.00" shape="0.00,1358.40 15000.00,1358.40"/>
    </edge>
    <edge id="e137" from="a137" to="b137" priority="-1">
        <lane id="e137_0" index="0" speed="50.00" length="15000.00" shape="0.00,1368.40 15000.00,1368.40"/>
    </edge>
    <edge id="e138" from="a138" to="b138" priority="-1">
        <lane id="e138_0" index="0" speed="50.00" length="15000.00" shape="0.00,1378.40 15000.00,1378.40"/>
    </edge>
    <edge id="e139" from="a139" to="b139" priority="-1">
        <lane id="e139_0" index="0" speed="50.00" length="15000.00" shape="0.00,1388.40 15000.00,1388.40"/>
    </edge>
    <edge id="e14" from="a14" to="b14" priority="-1">
        <lane id="e14_0" index="0" speed="50.00" length="15000.00" shape="0.00,138.40 15000.00,138.40"/>
    </edge>
    <edge id="e140" from="a140" to="b140" priority="-1">
        <lane id="e140_0" index="0" speed="50.00" length="15000.00" shape="0.00,1398.40 15000.00,1398.40"/>
    </edge>
    <edge id="e141" from="a141" to="b141" priority="-1">
        <lane id="e141_0" index="0" speed="50.00" length="15000.00" shape="0.00,1408.40 15000.00,1408.40"/>
    </edge>
    <edge id="e142" from="a142" to="b142" priority="-1">
        <lane id="e142_0" index="0" speed="50.00" length="15000.00" shape="0.00,1418.40 15000.00,1418.40"/>
    </edge>
    <edge id="e143" from="a143" to="b143" priority="-1">
        <lane id="e143_0" index="0" speed="50.00" length="15000.00" shape="0.00,1428.40 15000.00,1428.40"/>
    </edge>
    <edge id="e144" from="a144" to="b144" priority="-1">
        <lane id="e144_0" index="0" speed="50.00" length="15000.00" shape="0.00,1438.40 15000.00,1438.40"/>
    </edge>
    <edge id="e145" from="a145" to="b145" priority="-1">
        <lane id="e145_0" index="0" speed="50.00" length="15000.00" shape="0.00,1448.40 15000.00,1448.40"/>
    </edge>
    <edge id="e146" from="a146" to="b146" priority="-1">
        <lane id="e146_0" index="0" speed="50.00" length="15000.00" shape="0.00,1458.40 15000.00,1458.40"/>
    </edge>
    <edge id="e147" from="a147" to="b147" priority="-1">
        <lane id="e147_0" index="0" speed="50.00" length="15000.00" shape="0.00,1468.40 15000.00,1468.40"/>
    </edge>
    <edge id="e148" from="a148" to="b148" priority="-1">
        <lane id="e148_0" index="0" speed="50.00" length="15000.00" shape="0.00,1478.40 15000.00,1478.40"/>
    </edge>
    <edge id="e149" from="a149" to="b149" priority="-1">
        <lane id="e149_0" index="0" speed="50.00" length="15000.00" shape="0.00,1488.40 15000.00,1488.40"/>
    </edge>
    <edge id="e15" from="a15" to="b15" priority="-1">
        <lane id="e15_0" index="0" speed="50.00" length="15000.00" shape="0.00,148.40 15000.00,148.40"/>
    </edge>
    <edge id="e150" from="a150" to="b150" priority="-1">
        <lane id="e150_0" index="0" speed="50.00" length="15000.00" shape="0.00,1498.40 15000.00,1498.40"/>
    </edge>
    <edge id="e151" from="a151" to="b151" priority="-1">
        <lane id="e151_0" index="0" speed="50.00" length="15000.00" shape="0.00,1508.40 15000.00,1508.40"/>
    </edge>
    <edge id="e152" from="a152" to="b152" priority="-1">
        <lane id="e152_0" index="0" speed="50.00" length="15000.00" shape="0.00,1518.40 15000.00,1518.40"/>
    </edge>
    <edge id="e153" from="a153" to="b153" priority="-1">
        <lane id="e153_0" index="0" speed="50.00" length="15000.00" shape="0.00,1528.40 15000.00,1528.40"/>
    </edge>
    <edge id="e154" from="a154" to="b154" priority="-1">
        <lane id="e154_0" index="0" speed="50.00" length="15000.00" shape="0.00,1538.40 15000.00,1538.40"/>
    </edge>
    <edge id="e155" from="a155" to="b155" priority="-1">
        <lane id="e155_0" index="0" speed="50.00" length="15000.00" shape="0.00,1548.40 15000.00,1548.40"/>
    </edge>
    <edge id="e156" from="a156" to="b156" priority="-1">
        <lane id="e156_0" index="0" speed="50.00" length="15000.00" shape="0.00,1558.40 15000.00,1558.40"/>
    </edge>
    <edge id="e157" from="a157" to="b157" priority="-1">
        <lane id="e157_0" index="0" speed="50.00" length="15000.00" shape="0.00,1568.40 15000.00,1568.40"/>
    </edge>
    <edge id="e158" from="a158" to="b158" priority="-1">
        <lane id="e158_0" index="0" speed="50.00" length="15000.00" shape="0.00,1578.40 15000.00,1578.40"/>
    </edge>
    <edge id="e159" from="a159" to="b159" priority="-1">
        <lane id="e159_0" index="0" speed="50.00" length="15000.00" shape="0.00,1588.40 15000.00,1588.40"/>
    </edge>
    <edge id="e16" from="a16" to="b16" priority="-1">
        <lane id="e16_0" index="0" speed="50.00" length="15000.00" shape="0.00,158.40 15000.00,158.40"/>
    </edge>
    <edge id="e160" from="a160" to="b160" priority="-1">
        <lane id="e160_0" index="0" speed="50.00" length="15000.00" shape="0.00,1598.40 15000.00,1598.40"/>
    </edge>
    <edge id="e161" from="a161" to="b161" priority="-1">
        <lane id="e161_0" index="0" speed="50.00" length="15000.00" shape="0.00,1608.40 15000.00,1608.40"/>
    </edge>
    <edge id="e162" from="a162" to="b162" priority="-1">
        <lane id="e162_0" index="0" speed="50.00" length="15000.00" shape="0.00,1618.40 15000.00,1618.40"/>
    </edge>
    <edge id="e163" from="a163" to="b163" priority="-1">
        <lane id="e163_0" index="0" speed="50.00" length="15000.00" shape="0.00,1628.40 15000.00,1628.40"/>
    </edge>
    <edge id="e164" from="a164" to="b164" priority="-1">
        <lane id="e164_0" index="0" speed="50.00" length="15000.00" shape="0.00,1638.40 15000.00,1638.40"/>
    </edge>
    <edge id="e165" from="a165" to="b165" priority="-1">
        <lane id="e165_0" index="0" speed="50.00" length="15000.00" shape="0.00,1648.40 15000.00,1648.40"/>
    </edge>
    <edge id="e166" from="a166" to="b166" priority="-1">
        <lane id="e166_0" index="0" speed="50.00" length="15000.00" shape="0.00,1658.40 15000.00,1658.40"/>
    </edge>
    <edge id="e167" from="a167" to="b167" priority="-1">
        <lane id="e167_0" index="0" speed="50.00" length="15000.00" shape="0.00,1668.40 15000.00,1668.40"/>
    </edge>
    <edge id="e168" from="a168" to="b168" priority="-1">
        <lane id="e168_0" index="0" speed="50.00" length="15000.00" shape="0.00,1678.40 15000.00,1678.40"/>
    </edge>
    <edge id="e169" from="a169" to="b169" priority="-1">
        <lane id="e169_0" index="0" speed="50.00" length="15000.00" shape="0.00,1688.40 15000.00,1688.40"/>
    </edge>
    <edge id="e17" from="a17" to="b17" priority="-1">
        <lane id="e17_0" index="0" speed="50.00" length="15000.00" shape="0.00,168.40 15000.00,168.40"/>
    </edge>
    <edge id="e170" from="a170" to="b170" priority="-1">
        <lane id="e170_0" index="0" speed="50.00" length="15000.00" shape="0.00,1698.40 15000.00,1698.40"/>
    </edge>
    <edge id="e171" from="a171" to="b171" priority="-1">
        <lane id="e171_0" index="0" speed="50.00" length="15000.00" shape="0.00,1708.40 15000.00,1708.40"/>
    </edge>
    <edge id="e172" from="a172" to="b172" priority="-1">
        <lane id="e172_0" index="0" speed="50.00" length="15000.00" shape="0.00,1718.40 15000.00,1718.40"/>
    </edge>
    <edge id="e173" from="a173" to="b173" priority="-1">
        <lane id="e173_0" index="0" speed="50.00" length="15000.00" shape="0.00,1728.40 15000.00,1728.40"/>
    </edge>
    <edge id="e174" from="a174" to="b174" priority="-1">
        <lane id="e174_0" index="0" speed="50.00" length="15000.00" shape="0.00,1738.40 15000.00,1738.40"/>
    </edge>
    <edge id="e175" from="a175" to="b175" priority="-1">
        <lane id="e175_0" index="0" speed="50.00" length="15000.00" shape="0.00,1748.40 15000.00,1748.40"/>
    </edge>
    <edge id="e176" from="a176" to="b176" priority="-1">
        <lane id="e176_0" index="0" speed="50.00" length="15000.00" shape="0.00,1758.40 15000.00,1758.40"/>
    </edge>
    <edge id="e177" from="a177" to="b177" priority="-1">
        <lane id="e177_0" index="0" speed="50.00" length="15000.00" shape="0.00,1768.40 15000.00,1768.40"/>
    </edge>
    <edge id="e178" from="a178" to="b178" priority="-1">
        <lane id="e178_0" index="0" speed="50.00" length="15000.00" shape="0.00,1778.40 15000.00,1778.40"/>
    </edge>
    <edge id="e179" from="a179" to="b179" priority="-1">
        <lane id="e179_0" index="0" speed="50.00" length="15000.00" shape="0.00,1788.40 15000.00,1788.40"/>
    </edge>
    <edge id="e18" from="a18" to="b18" priority="-1">
        <lane id="e18_0" index="0" speed="50.00" length="15000.00" shape="0.00,178.40 15000.00,178.40"/>
    </edge>
    <edge id="e180" from="a180" to="b180" priority="-1">
        <lane id="e180_0" index="0" speed="50.00" length="15000.00" shape="0.00,1798.40 15000.00,1798.40"/>
    </edge>
    <edge id="e181" from="a181" to="b181" priority="-1">
        <lane id="e181_0" index="0" speed="50.00" length="15000.00" shape="0.00,1808.40 15000.00,1808.40"/>
    </edge>
    <edge id="e182" from="a182" to="b182" priority="-1">
        <lane id="e182_0" index="0" speed="50.00" length="15000.00" shape="0.00,1818.40 15000.00,1818.40"/>
    </edge>
    <edge id="e183" from="a183" to="b183" priority="-1">
        <lane id="e183_0" index="0" speed="50.00" length="15000.00" shape="0.00,1828.40 15000.00,1828.40"/>
    </edge>
    <edge id="e184" from="a184" to="b184" priority="-1">
        <lane id="e184_0" index="0" speed="50.00" length="15000.00" shape="0.00,1838.40 15000.00,1838.40"/>
    </edge>
    <edge id="e185" from="a185" to="b185" priority="-1">
        <lane id="e185_0" index="0" speed="50.00" length="15000.00" shape="0.00,1848.40 15000.00,1848.40"/>
    </edge>
    <edge id="e186" from="a186" to="b186" priority="-1">
        <lane id="e186_0" index="0" speed="50.00" length="15000.00" shape="0.00,1858.40 15000.00,1858.40"/>
    </edge>
    <edge id="e187" from="a187" to="b187" priority="-1">
        <lane id="e187_0" index="0" speed="50.00" length="15000.00" shape="0.00,1868.40 15000.00,1868.40"/>
    </edge>
    <edge id="e188" from="a188" to="b188" priority="-1">
        <lane id="e188_0" index="0" speed="50.00" length="15000.00" shape="0.00,1878.40 15000.00,1878.40"/>
    </edge>
    <edge id="e189" from="a189" to="b189" priority="-1">
        <lane id="e189_0" index="0" speed="50.00" length="15000.00" shape="0.00,1888.40 15000.00,1888.40"/>
    </edge>
    <edge id="e19" from="a19" to="b19" priority="-1">
        <lane id="e19_0" index="0" speed="50.00" length="15000.00" shape="0.00,188.40 15000.00,188.40"/>
    </edge>
    <edge id="e190" from="a190" to="b190" priority="-1">
        <lane id="e190_0" index="0" speed="50.00" length="15000.00" shape="0.00,1898.40 15000.00,1898.40"/>
    </edge>
    <edge id="e191" from="a191" to="b191" priority="-1">
        <lane id="e191_0" index="0" speed="50.00" length="15000.00" shape="0.00,1908.40 15000.00,1908.40"/>
    </edge>
    <edge id="e192" from="a192" to="b192" priority="-1">
        <lane id="e192_0" index="0" speed="50.00" length="15000.00" shape="0.00,1918.40 15000.00,1918.40"/>
    </edge>
    <edge id="e193" from="a193" to="b193" priority="-1">
        <lane id="e193_0" index="0" speed="50.00" length="15000.00" shape="0.00,1928.40 15000.00,1928.40"/>
    </edge>
    <edge id="e194" from="a194" to="b194" priority="-1">
        <lane id="e194_0" index="0" speed="50.00" length="15000.00" shape="0.00,1938.40 15000.00,1938.40"/>
    </edge>
    <edge id="e195" from="a195" to="b195" priority="-1">
        <lane id="e195_0" index="0" speed="50.00" length="15000.00" shape="0.00,1948.40 15000.00,1948.40"/>
    </edge>
    <edge id="e196" from="a196" to="b196" priority="-1">
        <lane id="e196_0" index="0" speed="50.00" length="15000.00" shape="0.00,1958.40 15000.00,1958.40"/>
    </edge>
    <edge id="e197" from="a197" to="b197" priority="-1">
        <lane id="e197_0" index="0" speed="50.00" length="15000.00" shape="0.00,1968.40 15000.00,1968.40"/>
    </edge>
    <edge id="e198" from="a198" to="b198" priority="-1">
        <lane id="e198_0" index="0" speed="50.00" length="15000.00" shape="0.00,1978.40 15000.00,1978.40"/>
    </edge>
    <edge id="e199" from="a199" to="b199" priority="-1">
        <lane id="e199_0" index="0" speed="50.00" length="15000.00" shape="0.00,1988.40 15000.00,1988.40"/>
    </edge>
    <edge id="e2" from="a2" to="b2" priority="-1">
        <lane id="e2_0" index="0" speed="50.00" length="15000.00" shape="0.00,18.40 15000.00,18.40"/>
    </edge>
    <edge id="e20" from="a20" to="b20" priority="-1">
        <lane id="e20_0" index="0" speed="50.00" length="15000.00" shape="0.00,198.40 15000.00,198.40"/>
    </edge>
    <edge id="e200" from="a200" to="b200" priority="-1">
        <lane id="e200_0" index="0" speed="50.00" length="15000.00" shape="0.00,1998.40 15000.00,1998.40"/>
    </edge>
    <edge id="e201" from="a201" to="b201" priority="-1">
        <lane id="e201_0" index="0" speed="50.00" length="15000.00" shape="0.00,2008.40 15000.00,2008.40"/>
    </edge>
    <edge id="e202" from="a202" to="b202" priority="-1">
        <lane id="e202_0" index="0" speed="50.00" length="15000.00" shape="0.00,2018.40 15000.00,2018.40"/>
    </edge>
    <edge id="e203" from="a203" to="b203" priority="-1">
        <lane id="e203_0" index="0" speed="50.00" length="15000.00" shape="0.00,2028.40 15000.00,2028.40"/>
    </edge>
    <edge id="e204" from="a204" to="b204" priority="-1">
        <lane id="e204_0" index="0" speed="50.00" length="15000.00" shape="0.00,2038.40 15000.00,2038.40"/>
    </edge>
    <edge id="e205" from="a205" to="b205" priority="-1">
        <lane id="e205_0" index="0" speed="50.00" length="15000.00" shape="0.00,2048.40 15000.00,2048.40"/>
    </edge>
    <edge id="e206" from="a206" to="b206" priority="-1">
        <lane id="e206_0" index="0" speed="50.00" length="15000.00" shape="0.00,2058.40 15000.00,2058.40"/>
    </edge>
    <edge id="e207" from="a207" to="b207" priority="-1">
        <lane id="e207_0" index="0" speed="50.00" length="15000.00" shape="0.00,2068.40 15000.00,2068.40"/>
    </edge>
    <edge id="e208" from="a208" to="b208" priority="-1">
        <lane id="e208_0" index="0" speed="50.00" length="15000.00" shape="0.00,2078.40 15000.00,2078.40"/>
    </edge>
    <edge id="e209" from="a209" to="b209" priority="-1">
        <lane id="e209_0" index="0" speed="50.00" length="15000.00" shape="0.00,2088.40 15000.00,2088.40"/>
    </edge>
    <edge id="e21" from="a21" to="b21" priority="-1">
        <lane id="e21_0" index="0" speed="50.00" length="15000.00" shape="0.00,208.40 15000.00,208.40"/>
    </edge>
    <edge id="e210" from="a210" to="b210" priority="-1">
        <lane id="e210_0" index="0" speed="50.00" length="15000.00" shape="0.00,2098.40 15000.00,2098.40"/>
    </edge>
    <edge id="e211" from="a211" to="b211" priority="-1">
        <lane id="e211_0" index="0" speed="50.00" length="15000.00" shape="0.00,2108.40 15000.00,2108.40"/>
    </edge>
    <edge id="e212" from="a212" to="b212" priority="-1">
        <lane id="e212_0" index="0" speed="50.00" length="15000.00" shape="0.00,2118.40 15000.00,2118.40"/>
    </edge>
    <edge id="e213" from="a213" to="b213" priority="-1">
        <lane id="e213_0" index="0" speed="50.00" length="15000.00" shape="0.00,2128.40 15000.00,2128.40"/>
    </edge>
    <edge id="e214" from="a214" to="b214" priority="-1">
        <lane id="e214_0" index="0" speed="50.00" length="15000.00" shape="0.00,2138.40 15000.00,2138.40"/>
    </edge>
    <edge id="e215" from="a215" to="b215" priority="-1">
        <lane id="e215_0" index="0" speed="50.00" length="15000.00" shape="0.00,2148.40 15000.00,2148.40"/>
    </edge>
    <edge id="e216" from="a216" to="b216" priority="-1">
        <lane id="e216_0" index="0" speed="50.00" length="15000.00" shape="0.00,2158.40 15000.00,2158.40"/>
    </edge>
    <edge id="e217" from="a217" to="b217" priority="-1">
        <lane id="e217_0" index="0" speed="50.00" length="15000.00" shape="0.00,2168.40 15000.00,2168.40"/>
    </edge>
    <edge id="e218" from="a218" to="b218" priority="-1">
        <lane id="e218_0" index="0" speed="50.00" length="15000.00" shape="0.00,2178.40 15000.00,2178.40"/>
    </edge>
    <edge id="e219" from="a219" to="b219" priority="-1">
        <lane id="e219_0" index="0" speed="50.00" length="15000.00" shape="0.00,2188.40 15000.00,2188.40"/>
    </edge>
    <edge id="e22" from="a22" to="b22" priority="-1">
        <lane id="e22_0" index="0" speed="50.00" length="15000.00" shape="0.00,218.40 15000.00,218.40"/>
    </edge>
    <edge id="e220" from="a220" to="b220" priority="-1">
        <lane id="e220_0" index="0" speed="50.00" length="15000.00" shape="0.00,2198.40 15000.00,2198.40"/>
    </edge>
    <edge id="e221" from="a221" to="b221" priority="-1">
        <lane id="e221_0" index="0" speed="50.00" length="15000.00" shape="0.00,2208.40 15000.00,2208.40"/>
    </edge>
    <edge id="e222" from="a222" to="b222" priority="-1">
        <lane id="e222_0" index="0" speed="50.00" length="15000.00" shape="0.00,2218.40 15000.00,2218.40"/>
    </edge>
    <edge id="e223" from="a223" to="b223" priority="-1">
        <lane id="e223_0" index="0" speed="50.00" length="15000.00" shape="0.00,2228.40 15000.00,2228.40"/>
    </edge>
    <edge id="e224" from="a224" to="b224" priority="-1">
        <lane id="e224_0" index="0" speed="50.00" length="15000.00" shape="0.00,2238.40 15000.00,2238.40"/>
    </edge>
    <edge id="e225" from="a225" to="b225" priority="-1">
        <lane id="e225_0" index="0" speed="50.00" length="15000.00" shape="0.00,2248.40 15000.00,2248.40"/>
    </edge>
    <edge id="e226" from="a226" to="b226" priority="-1">
        <lane id="e226_0" index="0" speed="50.00" length="15000.00" shape="0.00,2258.40 15000.00,2258.40"/>
    </edge>
    <edge id="e227" from="a227" to="b227" priority="-1">
        <lane id="e227_0" index="0" speed="50.00" length="15000.00" shape="0.00,2268.40 15000.00,2268.40"/>
    </edge>
    <edge id="e228" from="a228" to="b228" priority="-1">
        <lane id="e228_0" index="0" speed="50.00" length="15000.00" shape="0.00,2278.40 15000.00,2278.40"/>
    </edge>
    <edge id="e229" from="a229" to="b229" priority="-1">
        <lane id="e229_0" index="0" speed="50.00" length="15000.00" shape="0.00,2288.40 15000.00,2288.40"/>
    </edge>
    <edge id="e23" from="a23" to="b23" priority="-1">
        <lane id="e23_0" index="0" speed="50.00" length="15000.00" shape="0.00,228.40 15000.00,228.40"/>
    </edge>
    <edge id="e230" from="a230" to="b230" priority="-1">
        <lane id="e230_0" index="0" speed="50.00" length="15000.00" shape="0.00,2298.40 15000.00,2298.40"/>
    </edge>
    <edge id="e231" from="a231" to="b231" priority="-1">
        <lane id="e231_0" index="0" speed="50.00" length="15000.00" shape="0.00,2308.40 15000.00,2308.40"/>
    </edge>
    <edge id="e232" from="a232" to="b232" priority="-1">
        <lane id="e232_0" index="0" speed="50.00" length="15000.00" shape="0.00,2318.40 15000.00,2318.40"/>
    </edge>
    <edge id="e233" from="a233" to="b233" priority="-1">
        <lane id="e233_0" index="0" speed="50.00" length="15000.00" shape="0.00,2328.40 15000.00,2328.40"/>
    </edge>
    <edge id="e234" from="a234" to="b234" priority="-1">
        <lane id="e234_0" index="0" speed="50.00" length="15000.00" shape="0.00,2338.40 15000.00,2338.40"/>
    </edge>
    <edge id="e235" from="a235" to="b235" priority="-1">
        <lane id="e235_0" index="0" speed="50.00" length="15000.00" shape="0.00,2348.40 15000.00,2348.40"/>
    </edge>
    <edge id="e236" from="a236" to="b236" priority="-1">
        <lane id="e236_0" index="0" speed="50.00" length="15000.00" shape="0.00,2358.40 15000.00,2358.40"/>
    </edge>
    <edge id="e237" from="a237" to="b237" priority="-1">
        <lane id="e237_0" index="0" speed="50.00" length="15000.00" shape="0.00,2368.40 15000.00,2368.40"/>
    </edge>
    <edge id="e238" from="a238" to="b238" priority="-1">
        <lane id="e238_0" index="0" speed="50.00" length="15000.00" shape="0.00,2378.40 15000.00,2378.40"/>
    </edge>
    <edge id="e239" from="a239" to="b239" priority="-1">
        <lane id="e239_0" index="0" speed="50.00" length="15000.00" shape="0.00,2388.40 15000.00,2388.40"/>
    </edge>
    <edge id="e24" from="a24" to="b24" priority="-1">
        <lane id="e24_0" index="0" speed="50.00" length="15000.00" shape="0.00,238.40 15000.00,238.40"/>
    </edge>
    <edge id="e240" from="a240" to="b240" priority="-1">
        <lane id="e240_0" index="0" speed="50.00" length="15000.00" shape="0.00,2398.40 15000.00,2398.40"/>
    </edge>
    <edge id="e241" from="a241" to="b241" priority="-1">
        <lane id="e241_0" index="0" speed="50.00" length="15000.00" shape="0.00,2408.40 15000.00,2408.40"/>
    </edge>
    <edge id="e242" from="a242" to="b242" priority="-1">
        <lane id="e242_0" index="0" speed="50.00" length="15000.00" shape="0.00,2418.40 15000.00,2418.40"/>
    </edge>
    <edge id="e243" from="a243" to="b243" priority="-1">
        <lane id="e243_0" index="0" speed="50.00" length="15000.00" shape="0.00,2428.40 15000.00,2428.40"/>
    </edge>
    <edge id="e244" from="a244" to="b244" priority="-1">
        <lane id="e244_0" index="0" speed="50.00" length="15000.00" shape="0.00,2438.40 15000.00,2438.40"/>
    </edge>
    <edge id="e245" from="a245" to="b245" priority="-1">
        <lane id="e245_0" index="0" speed="50.00" length="15000.00" shape="0.00,2448.40 15000.00,2448.40"/>
    </edge>
    <edge id="e246" from="a246" to="b246" priority="-1">
        <lane id="e246_0" index="0" speed="50.00" length="15000.00" shape="0.00,2458.40 15000.00,2458.40"/>
    </edge>
    <edge id="e247" from="a247" to="b247" priority="-1">
        <lane id="e247_0" index="0" speed="50.00" length="15000.00" shape="0.00,2468.40 15000.00,2468.40"/>
    </edge>
    <edge id="e248" from="a248" to="b248" priority="-1">
        <lane id="e248_0" index="0" speed="50.00" length="15000.00" shape="0.00,2478.40 15000.00,2478.40"/>
    </edge>
    <edge id="e249" from="a249" to="b249" priority="-1">
        <lane id="e249_0" index="0" speed="50.00" length="15000.00" shape="0.00,2488.40 15000.00,2488.40"/>
    </edge>
    <edge id="e25" from="a25" to="b25" priority="-1">
        <lane id="e25_0" index="0" speed="50.00" length="15000.00" shape="0.00,248.40 15000.00,248.40"/>
    </edge>
    <edge id="e250" from="a250" to="b250" priority="-1">
        <lane id="e250_0" index="0" speed="50.00" length="15000.00" shape="0.00,2498.40 15000.00,2498.40"/>
    </edge>
    <edge id="e251" from="a251" to="b251" priority="-1">
        <lane id="e251_0" index="0" speed="50.00" length="15000.00" shape="0.00,2508.40 15000.00,2508.40"/>
    </edge>
    <edge id="e252" from="a252" to="b252" priority="-1">
        <lane id="e252_0" index="0" speed="50.00" length="15000.00" shape="0.00,2518.40 15000.00,2518.40"/>
    </edge>
    <edge id="e253" from="a253" to="b253" priority="-1">
        <lane id="e253_0" index="0" speed="50.00" length="15000.00" shape="0.00,2528.40 15000.00,2528.40"/>
    </edge>
    <edge id="e254" from="a254" to="b254" priority="-1">
        <lane id="e254_0" index="0" speed="50.00" length="15000.00" shape="0.00,2538.40 15000.00,2538.40"/>
    </edge>
    <edge id="e255" from="a255" to="b255" priority="-1">
        <lane id="e255_0" index="0" speed="50.00" length="15000.00" shape="0.00,2548.40 15000.00,2548.40"/>
    </edge>
    <edge id="e256" from="a256" to="b256" priority="-1">
        <lane id="e256_0" index="0" speed="50.00" length="15000.00" shape="0.00,2558.40 15000.00,2558.40"/>
    </edge>
    <edge id="e257" from="a257" to="b257" priority="-1">
        <lane id="e257_0" index="0" speed="50.00" length="15000.00" shape="0.00,2568.40 15000.00,2568.40"/>
    </edge>
    <edge id="e258" from="a258" to="b258" priority="-1">
        <lane id="e258_0" index="0" speed="50.00" length="15000.00" shape="0.00,2578.40 15000.00,2578.40"/>
    </edge>
    <edge id="e259" from="a259" to="b259" priority="-1">
        <lane id="e259_0" index="0" speed="50.00" length="15000.00" shape="0.00,2588.40 15000.00,2588.40"/>
    </edge>
    <edge id="e26" from="a26" to="b26" priority="-1">
        <lane id="e26_0" index="0" speed="50.00" length="15000.00" shape="0.00,258.40 15000.00,258.40"/>
    </edge>
    <edge id="e260" from="a260" to="b260" priority="-1">
        <lane id="e260_0" index="0" speed="50.00" length="15000.00" shape="0.00,2598.40 15000.00,2598.40"/>
    </edge>
    <edge id="e261" from="a261" to="b261" priority="-1">
        <lane id="e261_0" index="0" speed="50.00" length="15000.00" shape="0.00,2608.40 15000.00,2608.40"/>
    </edge>
    <edge id="e262" from="a262" to="b262" priority="-1">
        <lane id="e262_0" index="0" speed="50.00" length="15000.00" shape="0.00,2618.40 15000.00,2618.40"/>
    </edge>
    <edge id="e263" from="a263" to="b263" priority="-1">
        <lane id="e263_0" index="0" speed="50.00" length="15000.00" shape="0.00,2628.40 15000.00,2628.40"/>
    </edge>
    <edge id="e264" from="a264" to="b264" priority="-1">
        <lane id="e264_0" index="0" speed="50.00" length="15000.00" shape="0.00,2638.40 15000.00,2638.40"/>
    </edge>
    <edge id="e265" from="a265" to="b265" priority="-1">
        <lane id="e265_0" index="0" speed="50.00" length="15000.00" shape="0.00,2648.40 15000.00,2648.40"/>
    </edge>
    <edge id="e266" from="a266" to="b266" priority="-1">
        <lane id="e266_0" index="0" speed="50.00" length="15000.00" shape="0.00,2658.40 15000.00,2658.40"/>
    </edge>
    <edge id="e267" from="a267" to="b267" priority="-1">
        <lane id="e267_0" index="0" speed="50.00" length="15000.00" shape="0.00,2668.40 15000.00,2668.40"/>
    </edge>
    <edge id="e268" from="a268" to="b268" priority="-1">
        <lane id="e268_0" index="0" speed="50.00" length="15000.00" shape="0.00,2678.40 15000.00,2678.40"/>
    </edge>
    <edge id="e269" from="a269" to="b269" priority="-1">
        <lane id="e269_0" index="0" speed="50.00" length="15000.00" shape="0.00,2688.40 15000.00,2688.40"/>
    </edge>
    <edge id="e27" from="a27" to="b27" priority="-1">
        <lane id="e27_0" index="0" speed="50.00" length="15000.00" shape="0.00,268.40 15000.00,268.40"/>
    </edge>
    <edge id="e270" from="a270" to="b270" priority="-1">
        <lane id="e270_0" index="0" speed="50.00" length="15000.00" shape="0.00,2698.40 15000.00,2698.40"/>
    </edge>
    <edge id="e271" from="a271" to="b271" priority="-1">
        <lane id="e271_0" index="0" speed="50.00" length="15000.00" shape="0.00,2708.40 15000.00,2708.40"/>
    </edge>
    <edge id="e272" from="a272" to="b272" priority="-1">
        <lane id="e272_0" index="0" speed="50.00" length="15000.00" shape="0.00,2718.40 15000.00,2718.40"/>
    </edge>
    <edge id="e273" from="a273" to="b273" priority="-1">
        <lane id="e273_0" index="0" speed="50.00" length="15000.00" shape="0.00,2728.40 15000.00,2728.40"/>
    </edge>
    <edge id="e274" from="a274" to="b274" priority="-1">
        <lane id="e274_0" index="0" speed="50.00" length="15000.00" shape="0.00,2738.40 15000.00,2738.40"/>
    </edge>
    <edge id="e275" from="a275" to="b275" priority="-1">
        <lane id="e275_0" index="0" speed="50.00" length="15000.00" shape="0.00,2748.40 15000.00,2748.40"/>
    </edge>
    <edge id="e276" from="a276" to="b276" priority="-1">
        <lane id="e276_0" index="0" speed="50.00" length="15000.00" shape="0.00,2758.40 15000.00,2758.40"/>
    </edge>
    <edge id="e277" from="a277" to="b277" priority="-1">
        <lane id="e277_0" index="0" speed="50.00" length="15000.00" shape="0.00,2768.40 15000.00,2768.40"/>
    </edge>
    <edge id="e278" from="a278" to="b278" priority="-1">
        <lane id="e278_0" index="0" speed="50.00" length="15000.00" shape="0.00,2778.40 15000.00,2778.40"/>
    </edge>
    <edge id="e279" from="a279" to="b279" priority="-1">
        <lane id="e279_0" index="0" speed="50.00" length="15000.00" shape="0.00,2788.40 15000.00,2788.40"/>
    </edge>
    <edge id="e28" from="a28" to="b28" priority="-1">
        <lane id="e28_0" index="0" speed="50.00" length="15000.00" shape="0.00,278.40 15000.00,278.40"/>
    </edge>
    <edge id="e280" from="a280" to="b280" priority="-1">
        <lane id="e280_0" index="0" speed="50.00" length="15000.00" shape="0.00,2798.40 15000.00,2798.40"/>
    </edge>
    <edge id="e281" from="a281" to="b281" priority="-1">
        <lane id="e281_0" index="0" speed="50.00" length="15000.00" shape="0.00,2808.40 15000.00,2808.40"/>
    </edge>
    <edge id="e282" from="a282" to="b282" priority="-1">
        <lane id="e282_0" index="0" speed="50.00" length="15000.00" shape="0.00,2818.40 15000.00,2818.40"/>
    </edge>
    <edge id="e283" from="a283" to="b283" priority="-1">
        <lane id="e283_0" index="0" speed="50.00" length="15000.00" shape="0.00,2828.40 15000.00,2828.40"/>
    </edge>
    <edge id="e284" from="a284" to="b284" priority="-1">
        <lane id="e284_0" index="0" speed="50.00" length="15000.00" shape="0.00,2838.40 15000.00,2838.40"/>
    </edge>
    <edge id="e285" from="a285" to="b285" priority="-1">
        <lane id="e285_0" index="0" speed="50.00" length="15000.00" shape="0.00,2848.40 15000.00,2848.40"/>
    </edge>
    <edge id="e286" from="a286" to="b286" priority="-1">
        <lane id="e286_0" index="0" speed="50.00" length="15000.00" shape="0.00,2858.40 15000.00,2858.40"/>
    </edge>
    <edge id="e287" from="a287" to="b287" priority="-1">
        <lane id="e287_0" index="0" speed="50.00" length="15000.00" shape="0.00,2868.40 15000.00,2868.40"/>
    </edge>
    <edge id="e288" from="a288" to="b288" priority="-1">
        <lane id="e288_0" index="0" speed="50.00" length="15000.00" shape="0.00,2878.40 15000.00,2878.40"/>
    </edge>
    <edge id="e289" from="a289" to="b289" priority="-1">
        <lane id="e289_0" index="0" speed="50.00" length="15000.00" shape="0.00,2888.40 15000.00,2888.40"/>
    </edge>
    <edge id="e29" from="a29" to="b29" priority="-1">
        <lane id="e29_0" index="0" speed="50.00" length="15000.00" shape="0.00,288.40 15000.00,288.40"/>
    </edge>
    <edge id="e290" from="a290" to="b290" priority="-1">
        <lane id="e290_0" index="0" speed="50.00" length="15000.00" shape="0.00,2898.40 15000.00,2898.40"/>
    </edge>
    <edge id="e291" from="a291" to="b291" priority="-1">
        <lane id="e291_0" index="0" speed="50.00" length="15000.00" shape="0.00,2908.40 15000.00,2908.40"/>
    </edge>
    <edge id="e292" from="a292" to="b292" priority="-1">
        <lane id="e292_0" index="0" speed="50.00" length="15000.00" shape="0.00,2918.40 15000.00,2918.40"/>
    </edge>
    <edge id="e293" from="a293" to="b293" priority="-1">
        <lane id="e293_0" index="0" speed="50.00" length="15000.00" shape="0.00,2928.40 15000.00,2928.40"/>
    </edge>
    <edge id="e294" from="a294" to="b294" priority="-1">
        <lane id="e294_0" index="0" speed="50.00" length="15000.00" shape="0.00,2938.40 15000.00,2938.40"/>
    </edge>
    <edge id="e295" from="a295" to="b295" priority="-1">
        <lane id="e295_0" index="0" speed="50.00" length="15000.00" shape="0.00,2948.40 15000.00,2948.40"/>
    </edge>
    <edge id="e296" from="a296" to="b296" priority="-1">
        <lane id="e296_0" index="0" speed="50.00" length="15000.00" shape="0.00,2958.40 15000.00,2958.40"/>
    </edge>
    <edge id="e297" from="a297" to="b297" priority="-1">
        <lane id="e297_0" index="0" speed="50.00" length="15000.00" shape="0.00,2968.40 15000.00,2968.40"/>
    </edge>
    <edge id="e298" from="a298" to="b298" priority="-1">
        <lane id="e298_0" index="0" speed="50.00" length="15000.00" shape="0.00,2978.40 15000.00,2978.40"/>
    </edge>
    <edge id="e299" from="a299" to="b299" priority="-1">
        <lane id="e299_0" index="0" speed="50.00" length="15000.00" shape="0.00,2988.40 15000.00,2988.40"/>
    </edge>
    <edge id="e3" from="a3" to="b3" priority="-1">
        <lane id="e3_0" index="0" speed="50.00" length="15000.00" shape="0.00,28.40 15000.00,28.40"/>
    </edge>
    <edge id="e30" from="a30" to="b30" priority="-1">
        <lane id="e30_0" index="0" speed="50.00" length="15000.00" shape="0.00,298.40 15000.00,298.40"/>
    </edge>
    <edge id="e31" from="a31" to="b31" priority="-1">
        <lane id="e31_0" index="0" speed="50.00" length="15000.00" shape="0.00,308.40 15000.00,308.40"/>
    </edge>
    <edge id="e32" from="a32" to="b32" priority="-1">
        <lane id="e32_0" index="0" speed="50.00" length="15000.00" shape="0.00,318.40 15000.00,318.40"/>
    </edge>
    <edge id="e33" from="a33" to="b33" priority="-1">
        <lane id="e33_0" index="0" speed="50.00" length="15000.00" shape="0.00,328.40 15000.00,328.40"/>
    </edge>
    <edge id="e34" from="a34" to="b34" priority="-1">
        <lane id="e34_0" index="0" speed="50.00" length="15000.00" shape="0.00,338.40 15000.00,338.40"/>
    </edge>
    <edge id="e35" from="a35" to="b35" priority="-1">
        <lane id="e35_0" index="0" speed="50.00" length="15000.00" shape="0.00,348.40 15000.00,348.40"/>
    </edge>
    <edge id="e36" from="a36" to="b36" priority="-1">
        <lane id="e36_0" index="0" speed="50.00" length="15000.00" shape="0.00,358.40 15000.00,358.40"/>
    </edge>
    <edge id="e37" from="a37" to="b37" priority="-1">
        <lane id="e37_0" index="0" speed="50.00" length="15000.00" shape="0.00,368.40 15000.00,368.40"/>
    </edge>
    <edge id="e38" from="a38" to="b38" priority="-1">
        <lane id="e38_0" index="0" speed="50.00" length="15000.00" shape="0.00,378.40 15000.00,378.40"/>
    </edge>
    <edge id="e39" from="a39" to="b39" priority="-1">
        <lane id="e39_0" index="0" speed="50.00" length="15000.00" shape="0.00,388.40 15000.00,388.40"/>
    </edge>
    <edge id="e4" from="a4" to="b4" priority="-1">
        <lane id="e4_0" index="0" speed="50.00" length="15000.00" shape="0.00,38.40 15000.00,38.40"/>
    </edge>
    <edge id="e40" from="a40" to="b40" priority="-1">
        <lane id="e40_0" index="0" speed="50.00" length="15000.00" shape="0.00,398.40 15000.00,398.40"/>
    </edge>
    <edge id="e41" from="a41" to="b41" priority="-1">
        <lane id="e41_0" index="0" speed="50.00" length="15000.00" shape="0.00,408.40 15000.00,408.40"/>
    </edge>
    <edge id="e42" from="a42" to="b42" priority="-1">
        <lane id="e42_0" index="0" speed="50.00" length="15000.00" shape="0.00,418.40 15000.00,418.40"/>
    </edge>
    <edge id="e43" from="a43" to="b43" priority="-1">
        <lane id="e43_0" index="0" speed="50.00" length="15000.00" shape="0.00,428.40 15000.00,428.40"/>
    </edge>
    <edge id="e44" from="a44" to="b44" priority="-1">
        <lane id="e44_0" index="0" speed="50.00" length="15000.00" shape="0.00,438.40 15000.00,438.40"/>
    </edge>
    <edge id="e45" from="a45" to="b45" priority="-1">
        <lane id="e45_0" index="0" speed="50.00" length="15000.00" shape="0.00,448.40 15000.00,448.40"/>
    </edge>
    <edge id="e46" from="a46" to="b46" priority="-1">
        <lane id="e46_0" index="0" speed="50.00" length="15000.00" shape="0.00,458.40 15000.00,458.40"/>
    </edge>
    <edge id="e47" from="a47" to="b47" priority="-1">
        <lane id="e47_0" index="0" speed="50.00" length="15000.00" shape="0.00,468.40 15000.00,468.40"/>
    </edge>
    <edge id="e48" from="a48" to="b48" priority="-1">
        <lane id="e48_0" index="0" speed="50.00" length="15000.00" shape="0.00,478.40 15000.00,478.40"/>
    </edge>
    <edge id="e49" from="a49" to="b49" priority="-1">
        <lane id="e49_0" index="0" speed="50.00" length="15000.00" shape="0.00,488.40 15000.00,488.40"/>
    </edge>
    <edge id="e5" from="a5" to="b5" priority="-1">
        <lane id="e5_0" index="0" speed="50.00" length="15000.00" shape="0.00,48.40 15000.00,48.40"/>
    </edge>
    <edge id="e50" from="a50" to="b50" priority="-1">
        <lane id="e50_0" index="0" speed="50.00" length="15000.00" shape="0.00,498.40 15000.00,498.40"/>
    </edge>
    <edge id="e51" from="a51" to="b51" priority="-1">
        <lane id="e51_0" index="0" speed="50.00" length="15000.00" shape="0.00,508.40 15000.00,508.40"/>
    </edge>
    <edge id="e52" from="a52" to="b52" priority="-1">
        <lane id="e52_0" index="0" speed="50.00" length="15000.00" shape="0.00,518.40 15000.00,518.40"/>
    </edge>
    <edge id="e53" from="a53" to="b53" priority="-1">
        <lane id="e53_0" index="0" speed="50.00" length="15000.00" shape="0.00,528.40 15000.00,528.40"/>
    </edge>
    <edge id="e54" from="a54" to="b54" priority="-1">
        <lane id="e54_0" index="0" speed="50.00" length="15000.00" shape="0.00,538.40 15000.00,538.40"/>
    </edge>
    <edge id="e55" from="a55" to="b55" priority="-1">
        <lane id="e55_0" index="0" speed="50.00" length="15000.00" shape="0.00,548.40 15000.00,548.40"/>
    </edge>
    <edge id="e56" from="a56" to="b56" priority="-1">
        <lane id="e56_0" index="0" speed="50.00" length="15000.00" shape="0.00,558.40 15000.00,558.40"/>
    </edge>
    <edge id="e57" from="a57" to="b57" priority="-1">
        <lane id="e57_0" index="0" speed="50.00" length="15000.00" shape="0.00,568.40 15000.00,568.40"/>
    </edge>
    <edge id="e58" from="a58" to="b58" priority="-1">
        <lane id="e58_0" index="0" speed="50.00" length="15000.00" shape="0.00,578.40 15000.00,578.40"/>
    </edge>
    <edge id="e59" from="a59" to="b59" priority="-1">
        <lane id="e59_0" index="0" speed="50.00" length="15000.00" shape="0.00,588.40 15000.00,588.40"/>
    </edge>
    <edge id="e6" from="a6" to="b6" priority="-1">
        <lane id="e6_0" index="0" speed="50.00" length="15000.00" shape="0.00,58.40 15000.00,58.40"/>
    </edge>
    <edge id="e60" from="a60" to="b60" priority="-1">
        <lane id="e60_0" index="0" speed="50.00" length="15000.00" shape="0.00,598.40 15000.00,598.40"/>
    </edge>
    <edge id="e61" from="a61" to="b61" priority="-1">
        <lane id="e61_0" index="0" speed="50.00" length="15000.00" shape="0.00,608.40 15000.00,608.40"/>
    </edge>
    <edge id="e62" from="a62" to="b62" priority="-1">
        <lane id="e62_0" index="0" speed="50.00" length="15000.00" shape="0.00,618.40 15000.00,618.40"/>
    </edge>
    <edge id="e63" from="a63" to="b63" priority="-1">
        <lane id="e63_0" index="0" speed="50.00" length="15000.00" shape="0.00,628.40 15000.00,628.40"/>
    </edge>
    <edge id="e64" from="a64" to="b64" priority="-1">
        <lane id="e64_0" index="0" speed="50.00" length="15000.00" shape="0.00,638.40 15000.00,638.40"/>
    </edge>
    <edge id="e65" from="a65" to="b65" priority="-1">
        <lane id="e65_0" index="0" speed="50.00" length="15000.00" shape="0.00,648.40 15000.00,648.40"/>
    </edge>
    <edge id="e66" from="a66" to="b66" priority="-1">
        <lane id="e66_0" index="0" speed="50.00" length="15000.00" shape="0.00,658.40 15000.00,658.40"/>
    </edge>
    <edge id="e67" from="a67" to="b67" priority="-1">
        <lane id="e67_0" index="0" speed="50.00" length="15000.00" shape="0.00,668.40 15000.00,668.40"/>
    </edge>
    <edge id="e68" from="a68" to="b68" priority="-1">
        <lane id="e68_0" index="0" speed="50.00" length="15000.00" shape="0.00,678.40 15000.00,678.40"/>
    </edge>
    <edge id="e69" from="a69" to="b69" priority="-1">
        <lane id="e69_0" index="0" speed="50.00" length="15000.00" shape="0.00,688.40 15000.00,688.40"/>
    </edge>
    <edge id="e7" from="a7" to="b7" priority="-1">
        <lane id="e7_0" index="0" speed="50.00" length="15000.00" shape="0.00,68.40 15000.00,68.40"/>
    </edge>
    <edge id="e70" from="a70" to="b70" priority="-1">
        <lane id="e70_0" index="0" speed="50.00" length="15000.00" shape="0.00,698.40 15000.00,698.40"/>
    </edge>
    <edge id="e71" from="a71" to="b71" priority="-1">
        <lane id="e71_0" index="0" speed="50.00" length="15000.00" shape="0.00,708.40 15000.00,708.40"/>
    </edge>
    <edge id="e72" from="a72" to="b72" priority="-1">
        <lane id="e72_0" index="0" speed="50.00" length="15000.00" shape="0.00,718.40 15000.00,718.40"/>
    </edge>
    <edge id="e73" from="a73" to="b73" priority="-1">
        <lane id="e73_0" index="0" speed="50.00" length="15000.00" shape="0.00,728.40 15000.00,728.40"/>
    </edge>
    <edge id="e74" from="a74" to="b74" priority="-1">
        <lane id="e74_0" index="0" speed="50.00" length="15000.00" shape="0.00,738.40 15000.00,738.40"/>
    </edge>
    <edge id="e75" from="a75" to="b75" priority="-1">
        <lane id="e75_0" index="0" speed="50.00" length="15000.00" shape="0.00,748.40 15000.00,748.40"/>
    </edge>
    <edge id="e76" from="a76" to="b76" priority="-1">
        <lane id="e76_0" index="0" speed="50.00" length="15000.00" shape="0.00,758.40 15000.00,758.40"/>
    </edge>
    <edge id="e77" from="a77" to="b77" priority="-1">
        <lane id="e77_0" index="0" speed="50.00" length="15000.00" shape="0.00,768.40 15000.00,768.40"/>
    </edge>
    <edge id="e78" from="a78" to="b78" priority="-1">
        <lane id="e78_0" index="0" speed="50.00" length="15000.00" shape="0.00,778.40 15000.00,778.40"/>
    </edge>
    <edge id="e79" from="a79" to="b79" priority="-1">
        <lane id="e79_0" index="0" speed="50.00" length="15000.00" shape="0.00,788.40 15000.00,788.40"/>
    </edge>
    <edge id="e8" from="a8" to="b8" priority="-1">
        <lane id="e8_0" index="0" speed="50.00" length="15000.00" shape="0.00,78.40 15000.00,78.40"/>
    </edge>
    <edge id="e80" from="a80" to="b80" priority="-1">
        <lane id="e80_0" index="0" speed="50.00" length="15000.00" shape="0.00,798.40 15000.00,798.40"/>
    </edge>
    <edge id="e81" from="a81" to="b81" priority="-1">
        <lane id="e81_0" index="0" speed="50.00" length="15000.00" shape="0.00,808.40 15000.00,808.40"/>
    </edge>
    <edge id="e82" from="a82" to="b82" priority="-1">
        <lane id="e82_0" index="0" speed="50.00" length="15000.00" shape="0.00,818.40 15000.00,818.40"/>
    </edge>
    <edge id="e83" from="a83" to="b83" priority="-1">
        <lane id="e83_0" index="0" speed="50.00" length="15000.00" shape="0.00,828.40 15000.00,828.40"/>
    </edge>
    <edge id="e84" from="a84" to="b84" priority="-1">
        <lane id="e84_0" index="0" speed="50.00" length="15000.00" shape="0.00,838.40 15000.00,838.40"/>
    </edge>
    <edge id="e85" from="a85" to="b85" priority="-1">
        <lane id="e85_0" index="0" speed="50.00" length="15000.00" shape="0.00,848.40 15000.00,848.40"/>
    </edge>
    <edge id="e86" from="a86" to="b86" priority="-1">
        <lane id="e86_0" index="0" speed="50.00" length="15000.00" shape="0.00,858.40 15000.00,858.40"/>
    </edge>
    <edge id="e87" from="a87" to="b87" priority="-1">
        <lane id="e87_0" index="0" speed="50.00" length="15000.00" shape="0.00,868.40 15000.00,868.40"/>
    </edge>
    <edge id="e88" from="a88" to="b88" priority="-1">
        <lane id="e88_0" index="0" speed="50.00" length="15000.00" shape="0.00,878.40 15000.00,878.40"/>
    </edge>
    <edge id="e89" from="a89" to="b89" priority="-1">
        <lane id="e89_0" index="0" speed="50.00" length="15000.00" shape="0.00,888.40 15000.00,888.40"/>
    </edge>
    <edge id="e9" from="a9" to="b9" priority="-1">
        <lane id="e9_0" index="0" speed="50.00" length="15000.00" shape="0.00,88.40 15000.00,88.40"/>
    </edge>
    <edge id="e90" from="a90" to="b90" priority="-1">
        <lane id="e90_0" index="0" speed="50.00" length="15000.00" shape="0.00,898.40 15000.00,898.40"/>
    </edge>
    <edge id="e91" from="a91" to="b91" priority="-1">
        <lane id="e91_0" index="0" speed="50.00" length="15000.00" shape="0.00,908.40 15000.00,908.40"/>
    </edge>
    <edge id="e92" from="a92" to="b92" priority="-1">
        <lane id="e92_0" index="0" speed="50.00" length="15000.00" shape="0.00,918.40 15000.00,918.40"/>
    </edge>
    <edge id="e93" from="a93" to="b93" priority="-1">
        <lane id="e93_0" index="0" speed="50.00" length="15000.00" shape="0.00,928.40 15000.00,928.40"/>
    </edge>
    <edge id="e94" from="a94" to="b94" priority="-1">
        <lane id="e94_0" index="0" speed="50.00" length="15000.00" shape="0.00,938.40 15000.00,938.40"/>
    </edge>
    <edge id="e95" from="a95" to="b95" priority="-1">
        <lane id="e95_0" index="0" speed="50.00" length="15000.00" shape="0.00,948.40 15000.00,948.40"/>
    </edge>
    <edge id="e96" from="a96" to="b96" priority="-1">
        <lane id="e96_0" index="0" speed="50.00" length="15000.00" shape="0.00,958.40 15000.00,958.40"/>
    </edge>
    <edge id="e97" from="a97" to="b97" priority="-1">
        <lane id="e97_0" index="0" speed="50.00" length="15000.00" shape="0.00,968.40 15000.00,968.40"/>
    </edge>
    <edge id="e98" from="a98" to="b98" priority="-1">
        <lane id="e98_0" index="0" speed="50.00" length="15000.00" shape="0.00,978.40 15000.00,978.40"/>
    </edge>
    <edge id="e99" from="a99" to="b99" priority="-1">
        <lane id="e99_0" index="0" speed="50.00" length="15000.00" shape="0.00,988.40 15000.00,988.40"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="a1" type="dead_end" x="0.00" y="10.00" incLanes="" intLanes="" shape="0.00,10.00 0.00,6.80"/>
    <junction id="a10" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,96.80"/>
    <junction id="a100" type="dead_end" x="0.00" y="1000.00" incLanes="" intLanes="" shape="0.00,1000.00 0.00,996.80"/>
    <junction id="a101" type="dead_end" x="0.00" y="1010.00" incLanes="" intLanes="" shape="0.00,1010.00 0.00,1006.80"/>
    <junction id="a102" type="dead_end" x="0.00" y="1020.00" incLanes="" intLanes="" shape="0.00,1020.00 0.00,1016.80"/>
    <junction id="a103" type="dead_end" x="0.00" y="1030.00" incLanes="" intLanes="" shape="0.00,1030.00 0.00,1026.80"/>
    <junction id="a104" type="dead_end" x="0.00" y="1040.00" incLanes="" intLanes="" shape="0.00,1040.00 0.00,1036.80"/>
    <junction id="a105" type="dead_end" x="0.00" y="1050.00" incLanes="" intLanes="" shape="0.00,1050.00 0.00,1046.80"/>
    <junction id="a106" type="dead_end" x="0.00" y="1060.00" incLanes="" intLanes="" shape="0.00,1060.00 0.00,1056.80"/>
    <junction id="a107" type="dead_end" x="0.00" y="1070.00" incLanes="" intLanes="" shape="0.00,1070.00 0.00,1066.80"/>
    <junction id="a108" type="dead_end" x="0.00" y="1080.00" incLanes="" intLanes="" shape="0.00,1080.00 0.00,1076.80"/>
    <junction id="a109" type="dead_end" x="0.00" y="1090.00" incLanes="" intLanes="" shape="0.00,1090.00 0.00,1086.80"/>
    <junction id="a11" type="dead_end" x="0.00" y="110.00" incLanes="" intLanes="" shape="0.00,110.00 0.00,106.80"/>
    <junction id="a110" type="dead_end" x="0.00" y="1100.00" incLanes="" intLanes="" shape="0.00,1100.00 0.00,1096.80"/>
    <junction id="a111" type="dead_end" x="0.00" y="1110.00" incLanes="" intLanes="" shape="0.00,1110.00 0.00,1106.80"/>
    <junction id="a112" type="dead_end" x="0.00" y="1120.00" incLanes="" intLanes="" shape="0.00,1120.00 0.00,1116.80"/>
    <junction id="a113" type="dead_end" x="0.00" y="1130.00" incLanes="" intLanes="" shape="0.00,1130.00 0.00,1126.80"/>
    <junction id="a114" type="dead_end" x="0.00" y="1140.00" incLanes="" intLanes="" shape="0.00,1140.00 0.00,1136.80"/>
    <junction id="a115" type="dead_end" x="0.00" y="1150.00" incLanes="" intLanes="" shape="0.00,1150.00 0.00,1146.80"/>
    <junction id="a116" type="dead_end" x="0.00" y="1160.00" incLanes="" intLanes="" shape="0.00,1160.00 0.00,1156.80"/>
    <junction id="a117" type="dead_end" x="0.00" y="1170.00" incLanes="" intLanes="" shape="0.00,1170.00 0.00,1166.80"/>
    <junction id="a118" type="dead_end" x="0.00" y="1180.00" incLanes="" intLanes="" shape="0.00,1180.00 0.00,1176.80"/>
    <junction id="a119" type="dead_end" x="0.00" y="1190.00" incLanes="" intLanes="" shape="0.00,1190.00 0.00,1186.80"/>
    <junction id="a12" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,116.80"/>
    <junction id="a120" type="dead_end" x="0.00" y="1200.00" incLanes="" intLanes="" shape="0.00,1200.00 0.00,1196.80"/>
    <junction id="a121" type="dead_end" x="0.00" y="1210.00" incLanes="" intLanes="" shape="0.00,1210.00 0.00,1206.80"/>
    <junction id="a122" type="dead_end" x="0.00" y="1220.00" incLanes="" intLanes="" shape="0.00,1220.00 0.00,1216.80"/>
    <junction id="a123" type="dead_end" x="0.00" y="1230.00" incLanes="" intLanes="" shape="0.00,1230.00 0.00,1226.80"/>
    <junction id="a124" type="dead_end" x="0.00" y="1240.00" incLanes="" intLanes="" shape="0.00,1240.00 0.00,1236.80"/>
    <junction id="a125" type="dead_end" x="0.00" y="1250.00" incLanes="" intLanes="" shape="0.00,1250.00 0.00,1246.80"/>
    <junction id="a126" type="dead_end" x="0.00" y="1260.00" incLanes="" intLanes="" shape="0.00,1260.00 0.00,1256.80"/>
    <junction id="a127" type="dead_end" x="0.00" y="1270.00" incLanes="" intLanes="" shape="0.00,1270.00 0.00,1266.80"/>
    <junction id="a128" type="dead_end" x="0.00" y="1280.00" incLanes="" intLanes="" shape="0.00,1280.00 0.00,1276.80"/>
    <junction id="a129" type="dead_end" x="0.00" y="1290.00" incLanes="" intLanes="" shape="0.00,1290.00 0.00,1286.80"/>
    <junction id="a13" type="dead_end" x="0.00" y="130.00" incLanes="" intLanes="" shape="0.00,130.00 0.00,126.80"/>
    <junction id="a130" type="dead_end" x="0.00" y="1300.00" incLanes="" intLanes="" shape="0.00,1300.00 0.00,1296.80"/>
    <junction id="a131" type="dead_end" x="0.00" y="1310.00" incLanes="" intLanes="" shape="0.00,1310.00 0.00,1306.80"/>
    <junction id="a132" type="dead_end" x="0.00" y="1320.00" incLanes="" intLanes="" shape="0.00,1320.00 0.00,1316.80"/>
    <junction id="a133" type="dead_end" x="0.00" y="1330.00" incLanes="" intLanes="" shape="0.00,1330.00 0.00,1326.80"/>
    <junction id="a134" type="dead_end" x="0.00" y="1340.00" incLanes="" intLanes="" shape="0.00,1340.00 0.00,1336.80"/>
    <junction id="a135" type="dead_end" x="0.00" y="1350.00" incLanes="" intLanes="" shape="0.00,1350.00 0.00,1346.80"/>
    <junction id="a136" type="dead_end" x="0.00" y="1360.00" incLanes="" intLanes="" shape="0.00,1360.00 0.00,1356.80"/>
    <junction id="a137" type="dead_end" x="0.00" y="1370.00" incLanes="" intLanes="" shape="0.00,1370.00 0.00,1366.80"/>
    <junction id="a138" type="dead_end" x="0.00" y="1380.00" incLanes="" intLanes="" shape="0.00,1380.00 0.00,1376.80"/>
    <junction id="a139" type="dead_end" x="0.00" y="1390.00" incLanes="" intLanes="" shape="0.00,1390.00 0.00,1386.80"/>
    <junction id="a14" type="dead_end" x="0.00" y="140.00" incLanes="" intLanes="" shape="0.00,140.00 0.00,136.80"/>
    <junction id="a140" type="dead_end" x="0.00" y="1400.00" incLanes="" intLanes="" shape="0.00,1400.00 0.00,1396.80"/>
    <junction id="a141" type="dead_end" x="0.00" y="1410.00" incLanes="" intLanes="" shape="0.00,1410.00 0.00,1406.80"/>
    <junction id="a142" type="dead_end" x="0.00" y="1420.00" incLanes="" intLanes="" shape="0.00,1420.00 0.00,1416.80"/>
    <junction id="a143" type="dead_end" x="0.00" y="1430.00" incLanes="" intLanes="" shape="0.00,1430.00 0.00,1426.80"/>
    <junction id="a144" type="dead_end" x="0.00" y="1440.00" incLanes="" intLanes="" shape="0.00,1440.00 0.00,1436.80"/>
    <junction id="a145" type="dead_end" x="0.00" y="1450.00" incLanes="" intLanes="" shape="0.00,1450.00 0.00,1446.80"/>
    <junction id="a146" type="dead_end" x="0.00" y="1460.00" incLanes="" intLanes="" shape="0.00,1460.00 0.00,1456.80"/>
    <junction id="a147" type="dead_end" x="0.00" y="1470.00" incLanes="" intLanes="" shape="0.00,1470.00 0.00,1466.80"/>
    <junction id="a148" type="dead_end" x="0.00" y="1480.00" incLanes="" intLanes="" shape="0.00,1480.00 0.00,1476.80"/>
    <junction id="a149" type="dead_end" x="0.00" y="1490.00" incLanes="" intLanes="" shape="0.00,1490.00 0.00,1486.80"/>
    <junction id="a15" type="dead_end" x="0.00" y="150.00" incLanes="" intLanes="" shape="0.00,150.00 0.00,146.80"/>
    <junction id="a150" type="dead_end" x="0.00" y="1500.00" incLanes="" intLanes="" shape="0.00,1500.00 0.00,1496.80"/>
    <junction id="a151" type="dead_end" x="0.00" y="1510.00" incLanes="" intLanes="" shape="0.00,1510.00 0.00,1506.80"/>
    <junction id="a152" type="dead_end" x="0.00" y="1520.00" incLanes="" intLanes="" shape="0.00,1520.00 0.00,1516.80"/>
    <junction id="a153" type="dead_end" x="0.00" y="1530.00" incLanes="" intLanes="" shape="0.00,1530.00 0.00,1526.80"/>
    <junction id="a154" type="dead_end" x="0.00" y="1540.00" incLanes="" intLanes="" shape="0.00,1540.00 0.00,1536.80"/>
    <junction id="a155" type="dead_end" x="0.00" y="1550.00" incLanes="" intLanes="" shape="0.00,1550.00 0.00,1546.80"/>
    <junction id="a156" type="dead_end" x="0.00" y="1560.00" incLanes="" intLanes="" shape="0.00,1560.00 0.00,1556.80"/>
    <junction id="a157" type="dead_end" x="0.00" y="1570.00" incLanes="" intLanes="" shape="0.00,1570.00 0.00,1566.80"/>
    <junction id="a158" type="dead_end" x="0.00" y="1580.00" incLanes="" intLanes="" shape="0.00,1580.00 0.00,1576.80"/>
    <junction id="a159" type="dead_end" x="0.00" y="1590.00" incLanes="" intLanes="" shape="0.00,1590.00 0.00,1586.80"/>
    <junction id="a16" type="dead_end" x="0.00" y="160.00" incLanes="" intLanes="" shape="0.00,160.00 0.00,156.80"/>
    <junction id="a160" type="dead_end" x="0.00" y="1600.00" incLanes="" intLanes="" shape="0.00,1600.00 0.00,1596.80"/>
    <junction id="a161" type="dead_end" x="0.00" y="1610.00" incLanes="" intLanes="" shape="0.00,1610.00 0.00,1606.80"/>
    <junction id="a162" type="dead_end" x="0.00" y="1620.00" incLanes="" intLanes="" shape="0.00,1620.00 0.00,1616.80"/>
    <junction id="a163" type="dead_end" x="0.00" y="1630.00" incLanes="" intLanes="" shape="0.00,1630.00 0.00,1626.80"/>
    <junction id="a164" type="dead_end" x="0.00" y="1640.00" incLanes="" intLanes="" shape="0.00,1640.00 0.00,1636.80"/>
    <junction id="a165" type="dead_end" x="0.00" y="1650.00" incLanes="" intLanes="" shape="0.00,1650.00 0.00,1646.80"/>
    <junction id="a166" type="dead_end" x="0.00" y="1660.00" incLanes="" intLanes="" shape="0.00,1660.00 0.00,1656.80"/>
    <junction id="a167" type="dead_end" x="0.00" y="1670.00" incLanes="" intLanes="" shape="0.00,1670.00 0.00,1666.80"/>
    <junction id="a168" type="dead_end" x="0.00" y="1680.00" incLanes="" intLanes="" shape="0.00,1680.00 0.00,1676.80"/>
    <junction id="a169" type="dead_end" x="0.00" y="1690.00" incLanes="" intLanes="" shape="0.00,1690.00 0.00,1686.80"/>
    <junction id="a17" type="dead_end" x="0.00" y="170.00" incLanes="" intLanes="" shape="0.00,170.00 0.00,166.80"/>
    <junction id="a170" type="dead_end" x="0.00" y="1700.00" incLanes="" intLanes="" shape="0.00,1700.00 0.00,1696.80"/>
    <junction id="a171" type="dead_end" x="0.00" y="1710.00" incLanes="" intLanes="" shape="0.00,1710.00 0.00,1706.80"/>
    <junction id="a172" type="dead_end" x="0.00" y="1720.00" incLanes="" intLanes="" shape="0.00,1720.00 0.00,1716.80"/>
    <junction id="a173" type="dead_end" x="0.00" y="1730.00" incLanes="" intLanes="" shape="0.00,1730.00 0.00,1726.80"/>
    <junction id="a174" type="dead_end" x="0.00" y="1740.00" incLanes="" intLanes="" shape="0.00,1740.00 0.00,1736.80"/>
    <junction id="a175" type="dead_end" x="0.00" y="1750.00" incLanes="" intLanes="" shape="0.00,1750.00 0.00,1746.80"/>
    <junction id="a176" type="dead_end" x="0.00" y="1760.00" incLanes="" intLanes="" shape="0.00,1760.00 0.00,1756.80"/>
    <junction id="a177" type="dead_end" x="0.00" y="1770.00" incLanes="" intLanes="" shape="0.00,1770.00 0.00,1766.80"/>
    <junction id="a178" type="dead_end" x="0.00" y="1780.00" incLanes="" intLanes="" shape="0.00,1780.00 0.00,1776.80"/>
    <junction id="a179" type="dead_end" x="0.00" y="1790.00" incLanes="" intLanes="" shape="0.00,1790.00 0.00,1786.80"/>
    <junction id="a18" type="dead_end" x="0.00" y="180.00" incLanes="" intLanes="" shape="0.00,180.00 0.00,176.80"/>
    <junction id="a180" type="dead_end" x="0.00" y="1800.00" incLanes="" intLanes="" shape="0.00,1800.00 0.00,1796.80"/>
    <junction id="a181" type="dead_end" x="0.00" y="1810.00" incLanes="" intLanes="" shape="0.00,1810.00 0.00,1806.80"/>
    <junction id="a182" type="dead_end" x="0.00" y="1820.00" incLanes="" intLanes="" shape="0.00,1820.00 0.00,1816.80"/>
    <junction id="a183" type="dead_end" x="0.00" y="1830.00" incLanes="" intLanes="" shape="0.00,1830.00 0.00,1826.80"/>
    <junction id="a184" type="dead_end" x="0.00" y="1840.00" incLanes="" intLanes="" shape="0.00,1840.00 0.00,1836.80"/>
    <junction id="a185" type="dead_end" x="0.00" y="1850.00" incLanes="" intLanes="" shape="0.00,1850.00 0.00,1846.80"/>
    <junction id="a186" type="dead_end" x="0.00" y="1860.00" incLanes="" intLanes="" shape="0.00,1860.00 0.00,1856.80"/>
    <junction id="a187" type="dead_end" x="0.00" y="1870.00" incLanes="" intLanes="" shape="0.00,1870.00 0.00,1866.80"/>
    <junction id="a188" type="dead_end" x="0.00" y="1880.00" incLanes="" intLanes="" shape="0.00,1880.00 0.00,1876.80"/>
    <junction id="a189" type="dead_end" x="0.00" y="1890.00" incLanes="" intLanes="" shape="0.00,1890.00 0.00,1886.80"/>
    <junction id="a19" type="dead_end" x="0.00" y="190.00" incLanes="" intLanes="" shape="0.00,190.00 0.00,186.80"/>
    <junction id="a190" type="dead_end" x="0.00" y="1900.00" incLanes="" intLanes="" shape="0.00,1900.00 0.00,1896.80"/>
    <junction id="a191" type="dead_end" x="0.00" y="1910.00" incLanes="" intLanes="" shape="0.00,1910.00 0.00,1906.80"/>
    <junction id="a192" type="dead_end" x="0.00" y="1920.00" incLanes="" intLanes="" shape="0.00,1920.00 0.00,1916.80"/>
    <junction id="a193" type="dead_end" x="0.00" y="1930.00" incLanes="" intLanes="" shape="0.00,1930.00 0.00,1926.80"/>
    <junction id="a194" type="dead_end" x="0.00" y="1940.00" incLanes="" intLanes="" shape="0.00,1940.00 0.00,1936.80"/>
    <junction id="a195" type="dead_end" x="0.00" y="1950.00" incLanes="" intLanes="" shape="0.00,1950.00 0.00,1946.80"/>
    <junction id="a196" type="dead_end" x="0.00" y="1960.00" incLanes="" intLanes="" shape="0.00,1960.00 0.00,1956.80"/>
    <junction id="a197" type="dead_end" x="0.00" y="1970.00" incLanes="" intLanes="" shape="0.00,1970.00 0.00,1966.80"/>
    <junction id="a198" type="dead_end" x="0.00" y="1980.00" incLanes="" intLanes="" shape="0.00,1980.00 0.00,1976.80"/>
    <junction id="a199" type="dead_end" x="0.00" y="1990.00" incLanes="" intLanes="" shape="0.00,1990.00 0.00,1986.80"/>
    <junction id="a2" type="dead_end" x="0.00" y="20.00" incLanes="" intLanes="" shape="0.00,20.00 0.00,16.80"/>
    <junction id="a20" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="a200" type="dead_end" x="0.00" y="2000.00" incLanes="" intLanes="" shape="0.00,2000.00 0.00,1996.80"/>
    <junction id="a201" type="dead_end" x="0.00" y="2010.00" incLanes="" intLanes="" shape="0.00,2010.00 0.00,2006.80"/>
    <junction id="a202" type="dead_end" x="0.00" y="2020.00" incLanes="" intLanes="" shape="0.00,2020.00 0.00,2016.80"/>
    <junction id="a203" type="dead_end" x="0.00" y="2030.00" incLanes="" intLanes="" shape="0.00,2030.00 0.00,2026.80"/>
    <junction id="a204" type="dead_end" x="0.00" y="2040.00" incLanes="" intLanes="" shape="0.00,2040.00 0.00,2036.80"/>
    <junction id="a205" type="dead_end" x="0.00" y="2050.00" incLanes="" intLanes="" shape="0.00,2050.00 0.00,2046.80"/>
    <junction id="a206" type="dead_end" x="0.00" y="2060.00" incLanes="" intLanes="" shape="0.00,2060.00 0.00,2056.80"/>
    <junction id="a207" type="dead_end" x="0.00" y="2070.00" incLanes="" intLanes="" shape="0.00,2070.00 0.00,2066.80"/>
    <junction id="a208" type="dead_end" x="0.00" y="2080.00" incLanes="" intLanes="" shape="0.00,2080.00 0.00,2076.80"/>
    <junction id="a209" type="dead_end" x="0.00" y="2090.00" incLanes="" intLanes="" shape="0.00,2090.00 0.00,2086.80"/>
    <junction id="a21" type="dead_end" x="0.00" y="210.00" incLanes="" intLanes="" shape="0.00,210.00 0.00,206.80"/>
    <junction id="a210" type="dead_end" x="0.00" y="2100.00" incLanes="" intLanes="" shape="0.00,2100.00 0.00,2096.80"/>
    <junction id="a211" type="dead_end" x="0.00" y="2110.00" incLanes="" intLanes="" shape="0.00,2110.00 0.00,2106.80"/>
    <junction id="a212" type="dead_end" x="0.00" y="2120.00" incLanes="" intLanes="" shape="0.00,2120.00 0.00,2116.80"/>
    <junction id="a213" type="dead_end" x="0.00" y="2130.00" incLanes="" intLanes="" shape="0.00,2130.00 0.00,2126.80"/>
    <junction id="a214" type="dead_end" x="0.00" y="2140.00" incLanes="" intLanes="" shape="0.00,2140.00 0.00,2136.80"/>
    <junction id="a215" type="dead_end" x="0.00" y="2150.00" incLanes="" intLanes="" shape="0.00,2150.00 0.00,2146.80"/>
    <junction id="a216" type="dead_end" x="0.00" y="2160.00" incLanes="" intLanes="" shape="0.00,2160.00 0.00,2156.80"/>
    <junction id="a217" type="dead_end" x="0.00" y="2170.00" incLanes="" intLanes="" shape="0.00,2170.00 0.00,2166.80"/>
    <junction id="a218" type="dead_end" x="0.00" y="2180.00" incLanes="" intLanes="" shape="0.00,2180.00 0.00,2176.80"/>
    <junction id="a219" type="dead_end" x="0.00" y="2190.00" incLanes="" intLanes="" shape="0.00,2190.00 0.00,2186.80"/>
    <junction id="a22" type="dead_end" x="0.00" y="220.00" incLanes="" intLanes="" shape="0.00,220.00 0.00,216.80"/>
    <junction id="a220" type="dead_end" x="0.00" y="2200.00" incLanes="" intLanes="" shape="0.00,2200.00 0.00,2196.80"/>
    <junction id="a221" type="dead_end" x="0.00" y="2210.00" incLanes="" intLanes="" shape="0.00,2210.00 0.00,2206.80"/>
    <junction id="a222" type="dead_end" x="0.00" y="2220.00" incLanes="" intLanes="" shape="0.00,2220.00 0.00,2216.80"/>
    <junction id="a223" type="dead_end" x="0.00" y="2230.00" incLanes="" intLanes="" shape="0.00,2230.00 0.00,2226.80"/>
    <junction id="a224" type="dead_end" x="0.00" y="2240.00" incLanes="" intLanes="" shape="0.00,2240.00 0.00,2236.80"/>
    <junction id="a225" type="dead_end" x="0.00" y="2250.00" incLanes="" intLanes="" shape="0.00,2250.00 0.00,2246.80"/>
    <junction id="a226" type="dead_end" x="0.00" y="2260.00" incLanes="" intLanes="" shape="0.00,2260.00 0.00,2256.80"/>
    <junction id="a227" type="dead_end" x="0.00" y="2270.00" incLanes="" intLanes="" shape="0.00,2270.00 0.00,2266.80"/>
    <junction id="a228" type="dead_end" x="0.00" y="2280.00" incLanes="" intLanes="" shape="0.00,2280.00 0.00,2276.80"/>
    <junction id="a229" type="dead_end" x="0.00" y="2290.00" incLanes="" intLanes="" shape="0.00,2290.00 0.00,2286.80"/>
    <junction id="a23" type="dead_end" x="0.00" y="230.00" incLanes="" intLanes="" shape="0.00,230.00 0.00,226.80"/>
    <junction id="a230" type="dead_end" x="0.00" y="2300.00" incLanes="" intLanes="" shape="0.00,2300.00 0.00,2296.80"/>
    <junction id="a231" type="dead_end" x="0.00" y="2310.00" incLanes="" intLanes="" shape="0.00,2310.00 0.00,2306.80"/>
    <junction id="a232" type="dead_end" x="0.00" y="2320.00" incLanes="" intLanes="" shape="0.00,2320.00 0.00,2316.80"/>
    <junction id="a233" type="dead_end" x="0.00" y="2330.00" incLanes="" intLanes="" shape="0.00,2330.00 0.00,2326.80"/>
    <junction id="a234" type="dead_end" x="0.00" y="2340.00" incLanes="" intLanes="" shape="0.00,2340.00 0.00,2336.80"/>
    <junction id="a235" type="dead_end" x="0.00" y="2350.00" incLanes="" intLanes="" shape="0.00,2350.00 0.00,2346.80"/>
    <junction id="a236" type="dead_end" x="0.00" y="2360.00" incLanes="" intLanes="" shape="0.00,2360.00 0.00,2356.80"/>
    <junction id="a237" type="dead_end" x="0.00" y="2370.00" incLanes="" intLanes="" shape="0.00,2370.00 0.00,2366.80"/>
    <junction id="a238" type="dead_end" x="0.00" y="2380.00" incLanes="" intLanes="" shape="0.00,2380.00 0.00,2376.80"/>
    <junction id="a239" type="dead_end" x="0.00" y="2390.00" incLanes="" intLanes="" shape="0.00,2390.00 0.00,2386.80"/>
    <junction id="a24" type="dead_end" x="0.00" y="240.00" incLanes="" intLanes="" shape="0.00,240.00 0.00,236.80"/>
    <junction id="a240" type="dead_end" x="0.00" y="2400.00" incLanes="" intLanes="" shape="0.00,2400.00 0.00,2396.80"/>
    <junction id="a241" type="dead_end" x="0.00" y="2410.00" incLanes="" intLanes="" shape="0.00,2410.00 0.00,2406.80"/>
    <junction id="a242" type="dead_end" x="0.00" y="2420.00" incLanes="" intLanes="" shape="0.00,2420.00 0.00,2416.80"/>
    <junction id="a243" type="dead_end" x="0.00" y="2430.00" incLanes="" intLanes="" shape="0.00,2430.00 0.00,2426.80"/>
    <junction id="a244" type="dead_end" x="0.00" y="2440.00" incLanes="" intLanes="" shape="0.00,2440.00 0.00,2436.80"/>
    <junction id="a245" type="dead_end" x="0.00" y="2450.00" incLanes="" intLanes="" shape="0.00,2450.00 0.00,2446.80"/>
    <junction id="a246" type="dead_end" x="0.00" y="2460.00" incLanes="" intLanes="" shape="0.00,2460.00 0.00,2456.80"/>
    <junction id="a247" type="dead_end" x="0.00" y="2470.00" incLanes="" intLanes="" shape="0.00,2470.00 0.00,2466.80"/>
    <junction id="a248" type="dead_end" x="0.00" y="2480.00" incLanes="" intLanes="" shape="0.00,2480.00 0.00,2476.80"/>
    <junction id="a249" type="dead_end" x="0.00" y="2490.00" incLanes="" intLanes="" shape="0.00,2490.00 0.00,2486.80"/>
    <junction id="a25" type="dead_end" x="0.00" y="250.00" incLanes="" intLanes="" shape="0.00,250.00 0.00,246.80"/>
    <junction id="a250" type="dead_end" x="0.00" y="2500.00" incLanes="" intLanes="" shape="0.00,2500.00 0.00,2496.80"/>
    <junction id="a251" type="dead_end" x="0.00" y="2510.00" incLanes="" intLanes="" shape="0.00,2510.00 0.00,2506.80"/>
    <junction id="a252" type="dead_end" x="0.00" y="2520.00" incLanes="" intLanes="" shape="0.00,2520.00 0.00,2516.80"/>
    <junction id="a253" type="dead_end" x="0.00" y="2530.00" incLanes="" intLanes="" shape="0.00,2530.00 0.00,2526.80"/>
    <junction id="a254" type="dead_end" x="0.00" y="2540.00" incLanes="" intLanes="" shape="0.00,2540.00 0.00,2536.80"/>
    <junction id="a255" type="dead_end" x="0.00" y="2550.00" incLanes="" intLanes="" shape="0.00,2550.00 0.00,2546.80"/>
    <junction id="a256" type="dead_end" x="0.00" y="2560.00" incLanes="" intLanes="" shape="0.00,2560.00 0.00,2556.80"/>
    <junction id="a257" type="dead_end" x="0.00" y="2570.00" incLanes="" intLanes="" shape="0.00,2570.00 0.00,2566.80"/>
    <junction id="a258" type="dead_end" x="0.00" y="2580.00" incLanes="" intLanes="" shape="0.00,2580.00 0.00,2576.80"/>
    <junction id="a259" type="dead_end" x="0.00" y="2590.00" incLanes="" intLanes="" shape="0.00,2590.00 0.00,2586.80"/>
    <junction id="a26" type="dead_end" x="0.00" y="260.00" incLanes="" intLanes="" shape="0.00,260.00 0.00,256.80"/>
    <junction id="a260" type="dead_end" x="0.00" y="2600.00" incLanes="" intLanes="" shape="0.00,2600.00 0.00,2596.80"/>
    <junction id="a261" type="dead_end" x="0.00" y="2610.00" incLanes="" intLanes="" shape="0.00,2610.00 0.00,2606.80"/>
    <junction id="a262" type="dead_end" x="0.00" y="2620.00" incLanes="" intLanes="" shape="0.00,2620.00 0.00,2616.80"/>
    <junction id="a263" type="dead_end" x="0.00" y="2630.00" incLanes="" intLanes="" shape="0.00,2630.00 0.00,2626.80"/>
    <junction id="a264" type="dead_end" x="0.00" y="2640.00" incLanes="" intLanes="" shape="0.00,2640.00 0.00,2636.80"/>
    <junction id="a265" type="dead_end" x="0.00" y="2650.00" incLanes="" intLanes="" shape="0.00,2650.00 0.00,2646.80"/>
    <junction id="a266" type="dead_end" x="0.00" y="2660.00" incLanes="" intLanes="" shape="0.00,2660.00 0.00,2656.80"/>
    <junction id="a267" type="dead_end" x="0.00" y="2670.00" incLanes="" intLanes="" shape="0.00,2670.00 0.00,2666.80"/>
    <junction id="a268" type="dead_end" x="0.00" y="2680.00" incLanes="" intLanes="" shape="0.00,2680.00 0.00,2676.80"/>
    <junction id="a269" type="dead_end" x="0.00" y="2690.00" incLanes="" intLanes="" shape="0.00,2690.00 0.00,2686.80"/>
    <junction id="a27" type="dead_end" x="0.00" y="270.00" incLanes="" intLanes="" shape="0.00,270.00 0.00,266.80"/>
    <junction id="a270" type="dead_end" x="0.00" y="2700.00" incLanes="" intLanes="" shape="0.00,2700.00 0.00,2696.80"/>
    <junction id="a271" type="dead_end" x="0.00" y="2710.00" incLanes="" intLanes="" shape="0.00,2710.00 0.00,2706.80"/>
    <junction id="a272" type="dead_end" x="0.00" y="2720.00" incLanes="" intLanes="" shape="0.00,2720.00 0.00,2716.80"/>
    <junction id="a273" type="dead_end" x="0.00" y="2730.00" incLanes="" intLanes="" shape="0.00,2730.00 0.00,2726.80"/>
    <junction id="a274" type="dead_end" x="0.00" y="2740.00" incLanes="" intLanes="" shape="0.00,2740.00 0.00,2736.80"/>
    <junction id="a275" type="dead_end" x="0.00" y="2750.00" incLanes="" intLanes="" shape="0.00,2750.00 0.00,2746.80"/>
    <junction id="a276" type="dead_end" x="0.00" y="2760.00" incLanes="" intLanes="" shape="0.00,2760.00 0.00,2756.80"/>
    <junction id="a277" type="dead_end" x="0.00" y="2770.00" incLanes="" intLanes="" shape="0.00,2770.00 0.00,2766.80"/>
    <junction id="a278" type="dead_end" x="0.00" y="2780.00" incLanes="" intLanes="" shape="0.00,2780.00 0.00,2776.80"/>
    <junction id="a279" type="dead_end" x="0.00" y="2790.00" incLanes="" intLanes="" shape="0.00,2790.00 0.00,2786.80"/>
    <junction id="a28" type="dead_end" x="0.00" y="280.00" incLanes="" intLanes="" shape="0.00,280.00 0.00,276.80"/>
    <junction id="a280" type="dead_end" x="0.00" y="2800.00" incLanes="" intLanes="" shape="0.00,2800.00 0.00,2796.80"/>
    <junction id="a281" type="dead_end" x="0.00" y="2810.00" incLanes="" intLanes="" shape="0.00,2810.00 0.00,2806.80"/>
    <junction id="a282" type="dead_end" x="0.00" y="2820.00" incLanes="" intLanes="" shape="0.00,2820.00 0.00,2816.80"/>
    <junction id="a283" type="dead_end" x="0.00" y="2830.00" incLanes="" intLanes="" shape="0.00,2830.00 0.00,2826.80"/>
    <junction id="a284" type="dead_end" x="0.00" y="2840.00" incLanes="" intLanes="" shape="0.00,2840.00 0.00,2836.80"/>
    <junction id="a285" type="dead_end" x="0.00" y="2850.00" incLanes="" intLanes="" shape="0.00,2850.00 0.00,2846.80"/>
    <junction id="a286" type="dead_end" x="0.00" y="2860.00" incLanes="" intLanes="" shape="0.00,2860.00 0.00,2856.80"/>
    <junction id="a287" type="dead_end" x="0.00" y="2870.00" incLanes="" intLanes="" shape="0.00,2870.00 0.00,2866.80"/>
    <junction id="a288" type="dead_end" x="0.00" y="2880.00" incLanes="" intLanes="" shape="0.00,2880.00 0.00,2876.80"/>
    <junction id="a289" type="dead_end" x="0.00" y="2890.00" incLanes="" intLanes="" shape="0.00,2890.00 0.00,2886.80"/>
    <junction id="a29" type="dead_end" x="0.00" y="290.00" incLanes="" intLanes="" shape="0.00,290.00 0.00,286.80"/>
    <junction id="a290" type="dead_end" x="0.00" y="2900.00" incLanes="" intLanes="" shape="0.00,2900.00 0.00,2896.80"/>
    <junction id="a291" type="dead_end" x="0.00" y="2910.00" incLanes="" intLanes="" shape="0.00,2910.00 0.00,2906.80"/>
    <junction id="a292" type="dead_end" x="0.00" y="2920.00" incLanes="" intLanes="" shape="0.00,2920.00 0.00,2916.80"/>
    <junction id="a293" type="dead_end" x="0.00" y="2930.00" incLanes="" intLanes="" shape="0.00,2930.00 0.00,2926.80"/>
    <junction id="a294" type="dead_end" x="0.00" y="2940.00" incLanes="" intLanes="" shape="0.00,2940.00 0.00,2936.80"/>
    <junction id="a295" type="dead_end" x="0.00" y="2950.00" incLanes="" intLanes="" shape="0.00,2950.00 0.00,2946.80"/>
    <junction id="a296" type="dead_end" x="0.00" y="2960.00" incLanes="" intLanes="" shape="0.00,2960.00 0.00,2956.80"/>
    <junction id="a297" type="dead_end" x="0.00" y="2970.00" incLanes="" intLanes="" shape="0.00,2970.00 0.00,2966.80"/>
    <junction id="a298" type="dead_end" x="0.00" y="2980.00" incLanes="" intLanes="" shape="0.00,2980.00 0.00,2976.80"/>
    <junction id="a299" type="dead_end" x="0.00" y="2990.00" incLanes="" intLanes="" shape="0.00,2990.00 0.00,2986.80"/>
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
    <junction id="b0" type="dead_end" x="15000.00" y="0.00" incLanes="e0_0" intLanes="" shape="15000.00,-3.20 15000.00,0.00"/>
    <junction id="b1" type="dead_end" x="15000.00" y="10.00" incLanes="e1_0" intLanes="" shape="15000.00,6.80 15000.00,10.00"/>
    <junction id="b10" type="dead_end" x="15000.00" y="100.00" incLanes="e10_0" intLanes="" shape="15000.00,96.80 15000.00,100.00"/>
    <junction id="b100" type="dead_end" x="15000.00" y="1000.00" incLanes="e100_0" intLanes="" shape="15000.00,996.80 15000.00,1000.00"/>
    <junction id="b101" type="dead_end" x="15000.00" y="1010.00" incLanes="e101_0" intLanes="" shape="15000.00,1006.80 15000.00,1010.00"/>
    <junction id="b102" type="dead_end" x="15000.00" y="1020.00" incLanes="e102_0" intLanes="" shape="15000.00,1016.80 15000.00,1020.00"/>
    <junction id="b103" type="dead_end" x="15000.00" y="1030.00" incLanes="e103_0" intLanes="" shape="15000.00,1026.80 15000.00,1030.00"/>
    <junction id="b104" type="dead_end" x="15000.00" y="1040.00" incLanes="e104_0" intLanes="" shape="15000.00,1036.80 15000.00,1040.00"/>
    <junction id="b105" type="dead_end" x="15000.00" y="1050.00" incLanes="e105_0" intLanes="" shape="15000.00,1046.80 15000.00,1050.00"/>
    <junction id="b106" type="dead_end" x="15000.00" y="1060.00" incLanes="e106_0" intLanes="" shape="15000.00,1056.80 15000.00,1060.00"/>
    <junction id="b107" type="dead_end" x="15000.00" y="1070.00" incLanes="e107_0" intLanes="" shape="15000.00,1066.80 15000.00,1070.00"/>
    <junction id="b108" type="dead_end" x="15000.00" y="1080.00" incLanes="e108_0" intLanes="" shape="15000.00,1076.80 15000.00,1080.00"/>
    <junction id="b109" type="dead_end" x="15000.00" y="1090.00" incLanes="e109_0" intLanes="" shape="15000.00,1086.80 15000.00,1090.00"/>
    <junction id="b11" type="dead_end" x="15000.00" y="110.00" incLanes="e11_0" intLanes="" shape="15000.00,106.80 15000.00,110.00"/>
    <junction id="b110" type="dead_end" x="15000.00" y="1100.00" incLanes="e110_0" intLanes="" shape="15000.00,1096.80 15000.00,1100.00"/>
    <junction id="b111" type="dead_end" x="15000.00" y="1110.00" incLanes="e111_0" intLanes="" shape="15000.00,1106.80 15000.00,1110.00"/>
    <junction id="b112" type="dead_end" x="15000.00" y="1120.00" incLanes="e112_0" intLanes="" shape="15000.00,1116.80 15000.00,1120.00"/>
    <junction id="b113" type="dead_end" x="15000.00" y="1130.00" incLanes="e113_0" intLanes="" shape="15000.00,1126.80 15000.00,1130.00"/>
    <junction id="b114" type="dead_end" x="15000.00" y="1140.00" incLanes="e114_0" intLanes="" shape="15000.00,1136.80 15000.00,1140.00"/>
    <junction id="b115" type="dead_end" x="15000.00" y="1150.00" incLanes="e115_0" intLanes="" shape="15000.00,1146.80 15000.00,1150.00"/>
    <junction id="b116" type="dead_end" x="15000.00" y="1160.00" incLanes="e116_0" intLanes="" shape="15000.00,1156.80 15000.00,1160.00"/>
    <junction id="b117" type="dead_end" x="15000.00" y="1170.00" incLanes="e117_0" intLanes="" shape="15000.00,1166.80 15000.00,1170.00"/>
    <junction id="b118" type="dead_end" x="15000.00" y="1180.00" incLanes="e118_0" intLanes="" shape="15000.00,1176.80 15000.00,1180.00"/>
    <junction id="b119" type="dead_end" x="15000.00" y="1190.00" incLanes="e119_0" intLanes="" shape="15000.00,1186.80 15000.00,1190.00"/>
    <junction id="b12" type="dead_end" x="15000.00" y="120.00" incLanes="e12_0" intLanes="" shape="15000.00,116.80 15000.00,120.00"/>
    <junction id="b120" type="dead_end" x="15000.00" y="1200.00" incLanes="e120_0" intLanes="" shape="15000.00,1196.80 15000.00,1200.00"/>
    <junction id="b121" type="dead_end" x="15000.00" y="1210.00" incLanes="e121_0" intLanes="" shape="15000.00,1206.80 15000.00,1210.00"/>
    <junction id="b122" type="dead_end" x="15000.00" y="1220.00" incLanes="e122_0" intLanes="" shape="15000.00,1216.80 15000.00,1220.00"/>
    <junction id="b123" type="dead_end" x="15000.00" y="1230.00" incLanes="e123_0" intLanes="" shape="15000.00,1226.80 15000.00,1230.00"/>
    <junction id="b124" type="dead_end" x="15000.00" y="1240.00" incLanes="e124_0" intLanes="" shape="15000.00,1236.80 15000.00,1240.00"/>
    <junction id="b125" type="dead_end" x="15000.00" y="1250.00" incLanes="e125_0" intLanes="" shape="15000.00,1246.80 15000.00,1250.00"/>
    <junction id="b126" type="dead_end" x="15000.00" y="1260.00" incLanes="e126_0" intLanes="" shape="15000.00,1256.80 15000.00,1260.00"/>
    <junction id="b127" type="dead_end" x="15000.00" y="1270.00" incLanes="e127_0" intLanes="" shape="15000.00,1266.80 15000.00,1270.00"/>
    <junction id="b128" type="dead_end" x="15000.00" y="1280.00" incLanes="e128_0" intLanes="" shape="15000.00,1276.80 15000.00,1280.00"/>
    <junction id="b129" type="dead_end" x="15000.00" y="1290.00" incLanes="e129_0" intLanes="" shape="15000.00,1286.80 15000.00,1290.00"/>
    <junction id="b13" type="dead_end" x="15000.00" y="130.00" incLanes="e13_0" intLanes="" shape="15000.00,126.80 15000.00,130.00"/>
    <junction id="b130" type="dead_end" x="15000.00" y="1300.00" incLanes="e130_0" intLanes="" shape="15000.00,1296.80 15000.00,1300.00"/>
    <junction id="b131" type="dead_end" x="15000.00" y="1310.00" incLanes="e131_0" intLanes="" shape="15000.00,1306.80 15000.00,1310.00"/>
    <junction id="b132" type="dead_end" x="15000.00" y="1320.00" incLanes="e132_0" intLanes="" shape="15000.00,1316.80 15000.00,1320.00"/>
    <junction id="b133" type="dead_end" x="15000.00" y="1330.00" incLanes="e133_0" intLanes="" shape="15000.00,1326.80 15000.00,1330.00"/>
    <junction id="b134" type="dead_end" x="15000.00" y="1340.00" incLanes="e134_0" intLanes="" shape="15000.00,1336.80 15000.00,1340.00"/>
    <junction id="b135" type="dead_end" x="15000.00" y="1350.00" incLanes="e135_0" intLanes="" shape="15000.00,1346.80 15000.00,1350.00"/>
    <junction id="b136" type="dead_end" x="15000.00" y="1360.00" incLanes="e136_0" intLanes="" shape="15000.00,1356.80 15000.00,1360.00"/>
    <junction id="b137" type="dead_end" x="15000.00" y="1370.00" incLanes="e137_0" intLanes="" shape="15000.00,1366.80 15000.00,1370.00"/>
    <junction id="b138" type="dead_end" x="15000.00" y="1380.00" incLanes="e138_0" intLanes="" shape="15000.00,1376.80 15000.00,1380.00"/>
    <junction id="b139" type="dead_end" x="15000.00" y="1390.00" incLanes="e139_0" intLanes="" shape="15000.00,1386.80 15000.00,1390.00"/>
    <junction id="b14" type="dead_end" x="15000.00" y="140.00" incLanes="e14_0" intLanes="" shape="15000.00,136.80 15000.00,140.00"/>
    <junction id="b140" type="dead_end" x="15000.00" y="1400.00" incLanes="e140_0" intLanes="" shape="15000.00,1396.80 15000.00,1400.00"/>
    <junction id="b141" type="dead_end" x="15000.00" y="1410.00" incLanes="e141_0" intLanes="" shape="15000.00,1406.80 15000.00,1410.00"/>
    <junction id="b142" type="dead_end" x="15000.00" y="1420.00" incLanes="e142_0" intLanes="" shape="15000.00,1416.80 15000.00,1420.00"/>
    <junction id="b143" type="dead_end" x="15000.00" y="1430.00" incLanes="e143_0" intLanes="" shape="15000.00,1426.80 15000.00,1430.00"/>
    <junction id="b144" type="dead_end" x="15000.00" y="1440.00" incLanes="e144_0" intLanes="" shape="15000.00,1436.80 15000.00,1440.00"/>
    <junction id="b145" type="dead_end" x="15000.00" y="1450.00" incLanes="e145_0" intLanes="" shape="15000.00,1446.80 15000.00,1450.00"/>
    <junction id="b146" type="dead_end" x="15000.00" y="1460.00" incLanes="e146_0" intLanes="" shape="15000.00,1456.80 15000.00,1460.00"/>
    <junction id="b147" type="dead_end" x="15000.00" y="1470.00" incLanes="e147_0" intLanes="" shape="15000.00,1466.80 15000.00,1470.00"/>
    <junction id="b148" type="dead_end" x="15000.00" y="1480.00" incLanes="e148_0" intLanes="" shape="15000.00,1476.80 15000.00,1480.00"/>
    <junction id="b149" type="dead_end" x="15000.00" y="1490.00" incLanes="e149_0" intLanes="" shape="15000.00,1486.80 15000.00,1490.00"/>
    <junction id="b15" type="dead_end" x="15000.00" y="150.00" incLanes="e15_0" intLanes="" shape="15000.00,146.80 15000.00,150.00"/>
    <junction id="b150" type="dead_end" x="15000.00" y="1500.00" incLanes="e150_0" intLanes="" shape="15000.00,1496.80 15000.00,1500.00"/>
    <junction id="b151" type="dead_end" x="15000.00" y="1510.00" incLanes="e151_0" intLanes="" shape="15000.00,1506.80 15000.00,1510.00"/>
    <junction id="b152" type="dead_end" x="15000.00" y="1520.00" incLanes="e152_0" intLanes="" shape="15000.00,1516.80 15000.00,1520.00"/>
    <junction id="b153" type="dead_end" x="15000.00" y="1530.00" incLanes="e153_0" intLanes="" shape="15000.00,1526.80 15000.00,1530.00"/>
    <junction id="b154" type="dead_end" x="15000.00" y="1540.00" incLanes="e154_0" intLanes="" shape="15000.00,1536.80 15000.00,1540.00"/>
    <junction id="b155" type="dead_end" x="15000.00" y="1550.00" incLanes="e155_0" intLanes="" shape="15000.00,1546.80 15000.00,1550.00"/>
    <junction id="b156" type="dead_end" x="15000.00" y="1560.00" incLanes="e156_0" intLanes="" shape="15000.00,1556.80 15000.00,1560.00"/>
    <junction id="b157" type="dead_end" x="15000.00" y="1570.00" incLanes="e157_0" intLanes="" shape="15000.00,1566.80 15000.00,1570.00"/>
    <junction id="b158" type="dead_end" x="15000.00" y="1580.00" incLanes="e158_0" intLanes="" shape="15000.00,1576.80 15000.00,1580.00"/>
    <junction id="b159" type="dead_end" x="15000.00" y="1590.00" incLanes="e159_0" intLanes="" shape="15000.00,1586.80 15000.00,1590.00"/>
    <junction id="b16" type="dead_end" x="15000.00" y="160.00" incLanes="e16_0" intLanes="" shape="15000.00,156.80 15000.00,160.00"/>
    <junction id="b160" type="dead_end" x="15000.00" y="1600.00" incLanes="e160_0" intLanes="" shape="15000.00,1596.80 15000.00,1600.00"/>
    <junction id="b161" type="dead_end" x="15000.00" y="1610.00" incLanes="e161_0" intLanes="" shape="15000.00,1606.80 15000.00,1610.00"/>
    <junction id="b162" type="dead_end" x="15000.00" y="1620.00" incLanes="e162_0" intLanes="" shape="15000.00,1616.80 15000.00,1620.00"/>
    <junction id="b163" type="dead_end" x="15000.00" y="1630.00" incLanes="e163_0" intLanes="" shape="15000.00,1626.80 15000.00,1630.00"/>
    <junction id="b164" type="dead_end" x="15000.00" y="1640.00" incLanes="e164_0" intLanes="" shape="15000.00,1636.80 15000.00,1640.00"/>
    <junction id="b165" type="dead_end" x="15000.00" y="1650.00" incLanes="e165_0" intLanes="" shape="15000.00,1646.80 15000.00,1650.00"/>
    <junction id="b166" type="dead_end" x="15000.00" y="1660.00" incLanes="e166_0" intLanes="" shape="15000.00,1656.80 15000.00,1660.00"/>
    <junction id="b167" type="dead_end" x="15000.00" y="1670.00" incLanes="e167_0" intLanes="" shape="15000.00,1666.80 15000.00,1670.00"/>
    <junction id="b168" type="dead_end" x="15000.00" y="1680.00" incLanes="e168_0" intLanes="" shape="15000.00,1676.80 15000.00,1680.00"/>
    <junction id="b169" type="dead_end" x="15000.00" y="1690.00" incLanes="e169_0" intLanes="" shape="15000.00,1686.80 15000.00,1690.00"/>
    <junction id="b17" type="dead_end" x="15000.00" y="170.00" incLanes="e17_0" intLanes="" shape="15000.00,166.80 15000.00,170.00"/>
    <junction id="b170" type="dead_end" x="15000.00" y="1700.00" incLanes="e170_0" intLanes="" shape="15000.00,1696.80 15000.00,1700.00"/>
    <junction id="b171" type="dead_end" x="15000.00" y="1710.00" incLanes="e171_0" intLanes="" shape="15000.00,1706.80 15000.00,1710.00"/>
    <junction id="b172" type="dead_end" x="15000.00" y="1720.00" incLanes="e172_0" intLanes="" shape="15000.00,1716.80 15000.00,1720.00"/>
    <junction id="b173" type="dead_end" x="15000.00" y="1730.00" incLanes="e173_0" intLanes="" shape="15000.00,1726.80 15000.00,1730.00"/>
    <junction id="b174" type="dead_end" x="15000.00" y="1740.00" incLanes="e174_0" intLanes="" shape="15000.00,1736.80 15000.00,1740.00"/>
    <junction id="b175" type="dead_end" x="15000.00" y="1750.00" incLanes="e175_0" intLanes="" shape="15000.00,1746.80 15000.00,1750.00"/>
    <junction id="b176" type="dead_end" x="15000.00" y="1760.00" incLanes="e176_0" intLanes="" shape="15000.00,1756.80 15000.00,1760.00"/>
    <junction id="b177" type="dead_end" x="15000.00" y="1770.00" incLanes="e177_0" intLanes="" shape="15000.00,1766.80 15000.00,1770.00"/>
    <junction id="b178" type="dead_end" x="15000.00" y="1780.00" incLanes="e178_0" intLanes="" shape="15000.00,1776.80 15000.00,1780.00"/>
    <junction id="b179" type="dead_end" x="15000.00" y="1790.00" incLanes="e179_0" intLanes="" shape="15000.00,1786.80 15000.00,1790.00"/>
    <junction id="b18" type="dead_end" x="15000.00" y="180.00" incLanes="e18_0" intLanes="" shape="15000.00,176.80 15000.00,180.00"/>
    <junction id="b180" type="dead_end" x="15000.00" y="1800.00" incLanes="e180_0" intLanes="" shape="15000.00,1796.80 15000.00,1800.00"/>
    <junction id="b181" type="dead_end" x="15000.00" y="1810.00" incLanes="e181_0" intLanes="" shape="15000.00,1806.80 15000.00,1810.00"/>
    <junction id="b182" type="dead_end" x="15000.00" y="1820.00" incLanes="e182_0" intLanes="" shape="15000.00,1816.80 15000.00,1820.00"/>
    <junction id="b183" type="dead_end" x="15000.00" y="1830.00" incLanes="e183_0" intLanes="" shape="15000.00,1826.80 15000.00,1830.00"/>
    <junction id="b184" type="dead_end" x="15000.00" y="1840.00" incLanes="e184_0" intLanes="" shape="15000.00,1836.80 15000.00,1840.00"/>
    <junction id="b185" type="dead_end" x="15000.00" y="1850.00" incLanes="e185_0" intLanes="" shape="15000.00,1846.80 15000.00,1850.00"/>
    <junction id="b186" type="dead_end" x="15000.00" y="1860.00" incLanes="e186_0" intLanes="" shape="15000.00,1856.80 15000.00,1860.00"/>
    <junction id="b187" type="dead_end" x="15000.00" y="1870.00" incLanes="e187_0" intLanes="" shape="15000.00,1866.80 15000.00,1870.00"/>
    <junction id="b188" type="dead_end" x="15000.00" y="1880.00" incLanes="e188_0" intLanes="" shape="15000.00,1876.80 15000.00,1880.00"/>
    <junction id="b189" type="dead_end" x="15000.00" y="1890.00" incLanes="e189_0" intLanes="" shape="15000.00,1886.80 15000.00,1890.00"/>
    <junction id="b19" type="dead_end" x="15000.00" y="190.00" incLanes="e19_0" intLanes="" shape="15000.00,186.80 15000.00,190.00"/>
    <junction id="b190" type="dead_end" x="15000.00" y="1900.00" incLanes="e190_0" intLanes="" shape="15000.00,1896.80 15000.00,1900.00"/>
    <junction id="b191" type="dead_end" x="15000.00" y="1910.00" incLanes="e191_0" intLanes="" shape="15000.00,1906.80 15000.00,1910.00"/>
    <junction id="b192" type="dead_end" x="15000.00" y="1920.00" incLanes="e192_0" intLanes="" shape="15000.00,1916.80 15000.00,1920.00"/>
    <junction id="b193" type="dead_end" x="15000.00" y="1930.00" incLanes="e193_0" intLanes="" shape="15000.00,1926.80 15000.00,1930.00"/>
    <junction id="b194" type="dead_end" x="15000.00" y="1940.00" incLanes="e194_0" intLanes="" shape="15000.00,1936.80 15000.00,1940.00"/>
    <junction id="b195" type="dead_end" x="15000.00" y="1950.00" incLanes="e195_0" intLanes="" shape="15000.00,1946.80 15000.00,1950.00"/>
    <junction id="b196" type="dead_end" x="15000.00" y="1960.00" incLanes="e196_0" intLanes="" shape="15000.00,1956.80 15000.00,1960.00"/>
    <junction id="b197" type="dead_end" x="15000.00" y="1970.00" incLanes="e197_0" intLanes="" shape="15000.00,1966.80 15000.00,1970.00"/>
    <junction id="b198" type="dead_end" x="15000.00" y="1980.00" incLanes="e198_0" intLanes="" shape="15000.00,1976.80 15000.00,1980.00"/>
    <junction id="b199" type="dead_end" x="15000.00" y="1990.00" incLanes="e199_0" intLanes="" shape="15000.00,1986.80 15000.00,1990.00"/>
    <junction id="b2" type="dead_end" x="15000.00" y="20.00" incLanes="e2_0" intLanes="" shape="15000.00,16.80 15000.00,20.00"/>
    <junction id="b20" type="dead_end" x="15000.00" y="200.00" incLanes="e20_0" intLanes="" shape="15000.00,196.80 15000.00,200.00"/>
    <junction id="b200" type="dead_end" x="15000.00" y="2000.00" incLanes="e200_0" intLanes="" shape="15000.00,1996.80 15000.00,2000.00"/>
    <junction id="b201" type="dead_end" x="15000.00" y="2010.00" incLanes="e201_0" intLanes="" shape="15000.00,2006.80 15000.00,2010.00"/>
    <junction id="b202" type="dead_end" x="15000.00" y="2020.00" incLanes="e202_0" intLanes="" shape="15000.00,2016.80 15000.00,2020.00"/>
    <junction id="b203" type="dead_end" x="15000.00" y="2030.00" incLanes="e203_0" intLanes="" shape="15000.00,2026.80 15000.00,2030.00"/>
    <junction id="b204" type="dead_end" x="15000.00" y="2040.00" incLanes="e204_0" intLanes="" shape="15000.00,2036.80 15000.00,2040.00"/>
    <junction id="b205" type="dead_end" x="15000.00" y="2050.00" incLanes="e205_0" intLanes="" shape="15000.00,2046.80 15000.00,2050.00"/>
    <junction id="b206" type="dead_end" x="15000.00" y="2060.00" incLanes="e206_0" intLanes="" shape="15000.00,2056.80 15000.00,2060.00"/>
    <junction id="b207" type="dead_end" x="15000.00" y="2070.00" incLanes="e207_0" intLanes="" shape="15000.00,2066.80 15000.00,2070.00"/>
    <junction id="b208" type="dead_end" x="15000.00" y="2080.00" incLanes="e208_0" intLanes="" shape="15000.00,2076.80 15000.00,2080.00"/>
    <junction id="b209" type="dead_end" x="15000.00" y="2090.00" incLanes="e209_0" intLanes="" shape="15000.00,2086.80 15000.00,2090.00"/>
    <junction id="b21" type="dead_end" x="15000.00" y="210.00" incLanes="e21_0" intLanes="" shape="15000.00,206.80 15000.00,210.00"/>
    <junction id="b210" type="dead_end" x="15000.00" y="2100.00" incLanes="e210_0" intLanes="" shape="15000.00,2096.80 15000.00,2100.00"/>
    <junction id="b211" type="dead_end" x="15000.00" y="2110.00" incLanes="e211_0" intLanes="" shape="15000.00,2106.80 15000.00,2110.00"/>
    <junction id="b212" type="dead_end" x="15000.00" y="2120.00" incLanes="e212_0" intLanes="" shape="15000.00,2116.80 15000.00,2120.00"/>
    <junction id="b213" type="dead_end" x="15000.00" y="2130.00" incLanes="e213_0" intLanes="" shape="15000.00,2126.80 15000.00,2130.00"/>
    <junction id="b214" type="dead_end" x="15000.00" y="2140.00" incLanes="e214_0" intLanes="" shape="15000.00,2136.80 15000.00,2140.00"/>
    <junction id="b215" type="dead_end" x="15000.00" y="2150.00" incLanes="e215_0" intLanes="" shape="15000.00,2146.80 15000.00,2150.00"/>
    <junction id="b216" type="dead_end" x="15000.00" y="2160.00" incLanes="e216_0" intLanes="" shape="15000.00,2156.80 15000.00,2160.00"/>
    <junction id="b217" type="dead_end" x="15000.00" y="2170.00" incLanes="e217_0" intLanes="" shape="15000.00,2166.80 15000.00,2170.00"/>
    <junction id="b218" type="dead_end" x="15000.00" y="2180.00" incLanes="e218_0" intLanes="" shape="15000.00,2176.80 15000.00,2180.00"/>
    <junction id="b219" type="dead_end" x="15000.00" y="2190.00" incLanes="e219_0" intLanes="" shape="15000.00,2186.80 15000.00,2190.00"/>
    <junction id="b22" type="dead_end" x="15000.00" y="220.00" incLanes="e22_0" intLanes="" shape="15000.00,216.80 15000.00,220.00"/>
    <junction id="b220" type="dead_end" x="15000.00" y="2200.00" incLanes="e220_0" intLanes="" shape="15000.00,2196.80 15000.00,2200.00"/>
    <junction id="b221" type="dead_end" x="15000.00" y="2210.00" incLanes="e221_0" intLanes="" shape="15000.00,2206.80 15000.00,2210.00"/>
    <junction id="b222" type="dead_end" x="15000.00" y="2220.00" incLanes="e222_0" intLanes="" shape="15000.00,2216.80 15000.00,2220.00"/>
    <junction id="b223" type="dead_end" x="15000.00" y="2230.00" incLanes="e223_0" intLanes="" shape="15000.00,2226.80 15000.00,2230.00"/>
    <junction id="b224" type="dead_end" x="15000.00" y="2240.00" incLanes="e224_0" intLanes="" shape="15000.00,2236.80 15000.00,2240.00"/>
    <junction id="b225" type="dead_end" x="15000.00" y="2250.00" incLanes="e225_0" intLanes="" shape="15000.00,2246.80 15000.00,2250.00"/>
    <junction id="b226" type="dead_end" x="15000.00" y="2260.00" incLanes="e226_0" intLanes="" shape="15000.00,2256.80 15000.00,2260.00"/>
    <junction id="b227" type="dead_end" x="15000.00" y="2270.00" incLanes="e227_0" intLanes="" shape="15000.00,2266.80 15000.00,2270.00"/>
    <junction id="b228" type="dead_end" x="15000.00" y="2280.00" incLanes="e228_0" intLanes="" shape="15000.00,2276.80 15000.00,2280.00"/>
    <junction id="b229" type="dead_end" x="15000.00" y="2290.00" incLanes="e229_0" intLanes="" shape="15000.00,2286.80 15000.00,2290.00"/>
    <junction id="b23" type="dead_end" x="15000.00" y="230.00" incLanes="e23_0" intLanes="" shape="15000.00,226.80 15000.00,230.00"/>
    <junction id="b230" type="dead_end" x="15000.00" y="2300.00" incLanes="e230_0" intLanes="" shape="15000.00,2296.80 15000.00,2300.00"/>
    <junction id="b231" type="dead_end" x="15000.00" y="2310.00" incLanes="e231_0" intLanes="" shape="15000.00,2306.80 15000.00,2310.00"/>
    <junction id="b232" type="dead_end" x="15000.00" y="2320.00" incLanes="e232_0" intLanes="" shape="15000.00,2316.80 15000.00,2320.00"/>
    <junction id="b233" type="dead_end" x="15000.00" y="2330.00" incLanes="e233_0" intLanes="" shape="15000.00,2326.80 15000.00,2330.00"/>
    <junction id="b234" type="dead_end" x="15000.00" y="2340.00" incLanes="e234_0" intLanes="" shape="15000.00,2336.80 15000.00,2340.00"/>
    <junction id="b235" type="dead_end" x="15000.00" y="2350.00" incLanes="e235_0" intLanes="" shape="15000.00,2346.80 15000.00,2350.00"/>
    <junction id="b236" type="dead_end" x="15000.00" y="2360.00" incLanes="e236_0" intLanes="" shape="15000.00,2356.80 15000.00,2360.00"/>
    <junction id="b237" type="dead_end" x="15000.00" y="2370.00" incLanes="e237_0" intLanes="" shape="15000.00,2366.80 15000.00,2370.00"/>
    <junction id="b238" type="dead_end" x="15000.00" y="2380.00" incLanes="e238_0" intLanes="" shape="15000.00,2376.80 15000.00,2380.00"/>
    <junction id="b239" type="dead_end" x="15000.00" y="2390.00" incLanes="e239_0" intLanes="" shape="15000.00,2386.80 15000.00,2390.00"/>
    <junction id="b24" type="dead_end" x="15000.00" y="240.00" incLanes="e24_0" intLanes="" shape="15000.00,236.80 15000.00,240.00"/>
    <junction id="b240" type="dead_end" x="15000.00" y="2400.00" incLanes="e240_0" intLanes="" shape="15000.00,2396.80 15000.00,2400.00"/>
    <junction id="b241" type="dead_end" x="15000.00" y="2410.00" incLanes="e241_0" intLanes="" shape="15000.00,2406.80 15000.00,2410.00"/>
    <junction id="b242" type="dead_end" x="15000.00" y="2420.00" incLanes="e242_0" intLanes="" shape="15000.00,2416.80 15000.00,2420.00"/>
    <junction id="b243" type="dead_end" x="15000.00" y="2430.00" incLanes="e243_0" intLanes="" shape="15000.00,2426.80 15000.00,2430.00"/>
    <junction id="b244" type="dead_end" x="15000.00" y="2440.00" incLanes="e244_0" intLanes="" shape="15000.00,2436.80 15000.00,2440.00"/>
    <junction id="b245" type="dead_end" x="15000.00" y="2450.00" incLanes="e245_0" intLanes="" shape="15000.00,2446.80 15000.00,2450.00"/>
    <junction id="b246" type="dead_end" x="15000.00" y="2460.00" incLanes="e246_0" intLanes="" shape="15000.00,2456.80 15000.00,2460.00"/>
    <junction id="b247" type="dead_end" x="15000.00" y="2470.00" incLanes="e247_0" intLanes="" shape="15000.00,2466.80 15000.00,2470.00"/>
    <junction id="b248" type="dead_end" x="15000.00" y="2480.00" incLanes="e248_0" intLanes="" shape="15000.00,2476.80 15000.00,2480.00"/>
    <junction id="b249" type="dead_end" x="15000.00" y="2490.00" incLanes="e249_0" intLanes="" shape="15000.00,2486.80 15000.00,2490.00"/>
    <junction id="b25" type="dead_end" x="15000.00" y="250.00" incLanes="e25_0" intLanes="" shape="15000.00,246.80 15000.00,250.00"/>
    <junction id="b250" type="dead_end" x="15000.00" y="2500.00" incLanes="e250_0" intLanes="" shape="15000.00,2496.80 15000.00,2500.00"/>
    <junction id="b251" type="dead_end" x="15000.00" y="2510.00" incLanes="e251_0" intLanes="" shape="15000.00,2506.80 15000.00,2510.00"/>
    <junction id="b252" type="dead_end" x="15000.00" y="2520.00" incLanes="e252_0" intLanes="" shape="15000.00,2516.80 15000.00,2520.00"/>
    <junction id="b253" type="dead_end" x="15000.00" y="2530.00" incLanes="e253_0" intLanes="" shape="15000.00,2526.80 15000.00,2530.00"/>
    <junction id="b254" type="dead_end" x="15000.00" y="2540.00" incLanes="e254_0" intLanes="" shape="15000.00,2536.80 15000.00,2540.00"/>
    <junction id="b255" type="dead_end" x="15000.00" y="2550.00" incLanes="e255_0" intLanes="" shape="15000.00,2546.80 15000.00,2550.00"/>
    <junction id="b256" type="dead_end" x="15000.00" y="2560.00" incLanes="e256_0" intLanes="" shape="15000.00,2556.80 15000.00,2560.00"/>
    <junction id="b257" type="dead_end" x="15000.00" y="2570.00" incLanes="e257_0" intLanes="" shape="15000.00,2566.80 15000.00,2570.00"/>
    <junction id="b258" type="dead_end" x="15000.00" y="2580.00" incLanes="e258_0" intLanes="" shape="15000.00,2576.80 15000.00,2580.00"/>
    <junction id="b259" type="dead_end" x="15000.00" y="2590.00" incLanes="e259_0" intLanes="" shape="15000.00,2586.80 15000.00,2590.00"/>
    <junction id="b26" type="dead_end" x="15000.00" y="260.00" incLanes="e26_0" intLanes="" shape="15000.00,256.80 15000.00,260.00"/>
    <junction id="b260" type="dead_end" x="15000.00" y="2600.00" incLanes="e260_0" intLanes="" shape="15000.00,2596.80 15000.00,2600.00"/>
    <junction id="b261" type="dead_end" x="15000.00" y="2610.00" incLanes="e261_0" intLanes="" shape="15000.00,2606.80 15000.00,2610.00"/>
    <junction id="b262" type="dead_end" x="15000.00" y="2620.00" incLanes="e262_0" intLanes="" shape="15000.00,2616.80 15000.00,2620.00"/>
    <junction id="b263" type="dead_end" x="15000.00" y="2630.00" incLanes="e263_0" intLanes="" shape="15000.00,2626.80 15000.00,2630.00"/>
    <junction id="b264" type="dead_end" x="15000.00" y="2640.00" incLanes="e264_0" intLanes="" shape="15000.00,2636.80 15000.00,2640.00"/>
    <junction id="b265" type="dead_end" x="15000.00" y="2650.00" incLanes="e265_0" intLanes="" shape="15000.00,2646.80 15000.00,2650.00"/>
    <junction id="b266" type="dead_end" x="15000.00" y="2660.00" incLanes="e266_0" intLanes="" shape="15000.00,2656.80 15000.00,2660.00"/>
    <junction id="b267" type="dead_end" x="15000.00" y="2670.00" incLanes="e267_0" intLanes="" shape="15000.00,2666.80 15000.00,2670.00"/>
    <junction id="b268" type="dead_end" x="15000.00" y="2680.00" incLanes="e268_0" intLanes="" shape="15000.00,2676.80 15000.00,2680.00"/>
    <junction id="b269" type="dead_end" x="15000.00" y="2690.00" incLanes="e269_0" intLanes="" shape="15000.00,2686.80 15000.00,2690.00"/>
    <junction id="b27" type="dead_end" x="15000.00" y="270.00" incLanes="e27_0" intLanes="" shape="15000.00,266.80 15000.00,270.00"/>
    <junction id="b270" type="dead_end" x="15000.00" y="2700.00" incLanes="e270_0" intLanes="" shape="15000.00,2696.80 15000.00,2700.00"/>
    <junction id="b271" type="dead_end" x="15000.00" y="2710.00" incLanes="e271_0" intLanes="" shape="15000.00,2706.80 15000.00,2710.00"/>
    <junction id="b272" type="dead_end" x="15000.00" y="2720.00" incLanes="e272_0" intLanes="" shape="15000.00,2716.80 15000.00,2720.00"/>
    <junction id="b273" type="dead_end" x="15000.00" y="2730.00" incLanes="e273_0" intLanes="" shape="15000.00,2726.80 15000.00,2730.00"/>
    <junction id="b274" type="dead_end" x="15000.00" y="2740.00" incLanes="e274_0" intLanes="" shape="15000.00,2736.80 15000.00,2740.00"/>
    <junction id="b275" type="dead_end" x="15000.00" y="2750.00" incLanes="e275_0" intLanes="" shape="15000.00,2746.80 15000.00,2750.00"/>
    <junction id="b276" type="dead_end" x="15000.00" y="2760.00" incLanes="e276_0" intLanes="" shape="15000.00,2756.80 15000.00,2760.00"/>
    <junction id="b277" type="dead_end" x="15000.00" y="2770.00" incLanes="e277_0" intLanes="" shape="15000.00,2766.80 15000.00,2770.00"/>
    <junction id="b278" type="dead_end" x="15000.00" y="2780.00" incLanes="e278_0" intLanes="" shape="15000.00,2776.80 15000.00,2780.00"/>
    <junction id="b279" type="dead_end" x="15000.00" y="2790.00" incLanes="e279_0" intLanes="" shape="15000.00,2786.80 15000.00,2790.00"/>
    <junction id="b28" type="dead_end" x="15000.00" y="280.00" incLanes="e28_0" intLanes="" shape="15000.00,276.80 15000.00,280.00"/>
    <junction id="b280" type="dead_end" x="15000.00" y="2800.00" incLanes="e280_0" intLanes="" shape="15000.00,2796.80 15000.00,2800.00"/>
    <junction id="b281" type="dead_end" x="15000.00" y="2810.00" incLanes="e281_0" intLanes="" shape="15000.00,2806.80 15000.00,2810.00"/>
    <junction id="b282" type="dead_end" x="15000.00" y="2820.00" incLanes="e282_0" intLanes="" shape="15000.00,2816.80 15000.00,2820.00"/>
    <junction id="b283" type="dead_end" x="15000.00" y="2830.00" incLanes="e283_0" intLanes="" shape="15000.00,2826.80 15000.00,2830.00"/>
    <junction id="b284" type="dead_end" x="15000.00" y="2840.00" incLanes="e284_0" intLanes="" shape="15000.00,2836.80 15000.00,2840.00"/>
    <junction id="b285" type="dead_end" x="15000.00" y="2850.00" incLanes="e285_0" intLanes="" shape="15000.00,2846.80 15000.00,2850.00"/>
    <junction id="b286" type="dead_end" x="15000.00" y="2860.00" incLanes="e286_0" intLanes="" shape="15000.00,2856.80 15000.00,2860.00"/>
    <junction id="b287" type="dead_end" x="15000.00" y="2870.00" incLanes="e287_0" intLanes="" shape="15000.00,2866.80 15000.00,2870.00"/>
    <junction id="b288" type="dead_end" x="15000.00" y="2880.00" incLanes="e288_0" intLanes="" shape="15000.00,2876.80 15000.00,2880.00"/>
    <junction id="b289" type="dead_end" x="15000.00" y="2890.00" incLanes="e289_0" intLanes="" shape="15000.00,2886.80 15000.00,2890.00"/>
    <junction id="b29" type="dead_end" x="15000.00" y="290.00" incLanes="e29_0" intLanes="" shape="15000.00,286.80 15000.00,290.00"/>
    <junction id="b290" type="dead_end" x="15000.00" y="2900.00" incLanes="e290_0" intLanes="" shape="15000.00,2896.80 15000.00,2900.00"/>
    <junction id="b291" type="dead_end" x="15000.00" y="2910.00" incLanes="e291_0" intLanes="" shape="15000.00,2906.80 15000.00,2910.00"/>
    <junction id="b292" type="dead_end" x="15000.00" y="2920.00" incLanes="e292_0" intLanes="" shape="15000.00,2916.80 15000.00,2920.00"/>
    <junction id="b293" type="dead_end" x="15000.00" y="2930.00" incLanes="e293_0" intLanes="" shape="15000.00,2926.80 15000.00,2930.00"/>
    <junction id="b294" type="dead_end" x="15000.00" y="2940.00" incLanes="e294_0" intLanes="" shape="15000.00,2936.80 15000.00,2940.00"/>
    <junction id="b295" type="dead_end" x="15000.00" y="2950.00" incLanes="e295_0" intLanes="" shape="15000.00,2946.80 15000.00,2950.00"/>
    <junction id="b296" type="dead_end" x="15000.00" y="2960.00" incLanes="e296_0" intLanes="" shape="15000.00,2956.80 15000.00,2960.00"/>
    <junction id="b297" type="dead_end" x="15000.00" y="2970.00" incLanes="e297_0" intLanes="" shape="15000.00,2966.80 15000.00,2970.00"/>
    <junction id="b298" type="dead_end" x="15000.00" y="2980.00" incLanes="e298_0" intLanes="" shape="15000.00,2976.80 15000.00,2980.00"/>
    <junction id="b299" type="dead_end" x="15000.00" y="2990.00" incLanes="e299_0" intLanes="" shape="15000.00,2986.80 15000.00,2990.00"/>
    <junction id="b3" type="dead_end" x="15000.00" y="30.00" incLanes="e3_0" intLanes="" shape="15000.00,26.80 15000.00,30.00"/>
    <junction id="b30" type="dead_end" x="15000.00" y="300.00" incLanes="e30_0" intLanes="" shape="15000.00,296.80 15000.00,300.00"/>
    <junction id="b31" type="dead_end" x="15000.00" y="310.00" incLanes="e31_0" intLanes="" shape="15000.00,306.80 15000.00,310.00"/>
    <junction id="b32" type="dead_end" x="15000.00" y="320.00" incLanes="e32_0" intLanes="" shape="15000.00,316.80 15000.00,320.00"/>
    <junction id="b33" type="dead_end" x="15000.00" y="330.00" incLanes="e33_0" intLanes="" shape="15000.00,326.80 15000.00,330.00"/>
    <junction id="b34" type="dead_end" x="15000.00" y="340.00" incLanes="e34_0" intLanes="" shape="15000.00,336.80 15000.00,340.00"/>
    <junction id="b35" type="dead_end" x="15000.00" y="350.00" incLanes="e35_0" intLanes="" shape="15000.00,346.80 15000.00,350.00"/>
    <junction id="b36" type="dead_end" x="15000.00" y="360.00" incLanes="e36_0" intLanes="" shape="15000.00,356.80 15000.00,360.00"/>
    <junction id="b37" type="dead_end" x="15000.00" y="370.00" incLanes="e37_0" intLanes="" shape="15000.00,366.80 15000.00,370.00"/>
    <junction id="b38" type="dead_end" x="15000.00" y="380.00" incLanes="e38_0" intLanes="" shape="15000.00,376.80 15000.00,380.00"/>
    <junction id="b39" type="dead_end" x="15000.00" y="390.00" incLanes="e39_0" intLanes="" shape="15000.00,386.80 15000.00,390.00"/>
    <junction id="b4" type="dead_end" x="15000.00" y="40.00" incLanes="e4_0" intLanes="" shape="15000.00,36.80 15000.00,40.00"/>
    <junction id="b40" type="dead_end" x="15000.00" y="400.00" incLanes="e40_0" intLanes="" shape="15000.00,396.80 15000.00,400.00"/>
    <junction id="b41" type="dead_end" x="15000.00" y="410.00" incLanes="e41_0" intLanes="" shape="15000.00,406.80 15000.00,410.00"/>
    <junction id="b42" type="dead_end" x="15000.00" y="420.00" incLanes="e42_0" intLanes="" shape="15000.00,416.80 15000.00,420.00"/>
    <junction id="b43" type="dead_end" x="15000.00" y="430.00" incLanes="e43_0" intLanes="" shape="15000.00,426.80 15000.00,430.00"/>
    <junction id="b44" type="dead_end" x="15000.00" y="440.00" incLanes="e44_0" intLanes="" shape="15000.00,436.80 15000.00,440.00"/>
    <junction id="b45" type="dead_end" x="15000.00" y="450.00" incLanes="e45_0" intLanes="" shape="15000.00,446.80 15000.00,450.00"/>
    <junction id="b46" type="dead_end" x="15000.00" y="460.00" incLanes="e46_0" intLanes="" shape="15000.00,456.80 15000.00,460.00"/>
    <junction id="b47" type="dead_end" x="15000.00" y="470.00" incLanes="e47_0" intLanes="" shape="15000.00,466.80 15000.00,470.00"/>
    <junction id="b48" type="dead_end" x="15000.00" y="480.00" incLanes="e48_0" intLanes="" shape="15000.00,476.80 15000.00,480.00"/>
    <junction id="b49" type="dead_end" x="15000.00" y="490.00" incLanes="e49_0" intLanes="" shape="15000.00,486.80 15000.00,490.00"/>
    <junction id="b5" type="dead_end" x="15000.00" y="50.00" incLanes="e5_0" intLanes="" shape="15000.00,46.80 15000.00,50.00"/>
    <junction id="b50" type="dead_end" x="15000.00" y="500.00" incLanes="e50_0" intLanes="" shape="15000.00,496.80 15000.00,500.00"/>
    <junction id="b51" type="dead_end" x="15000.00" y="510.00" incLanes="e51_0" intLanes="" shape="15000.00,506.80 15000.00,510.00"/>
    <junction id="b52" type="dead_end" x="15000.00" y="520.00" incLanes="e52_0" intLanes="" shape="15000.00,516.80 15000.00,520.00"/>
    <junction id="b53" type="dead_end" x="15000.00" y="530.00" incLanes="e53_0" intLanes="" shape="15000.00,526.80 15000.00,530.00"/>
    <junction id="b54" type="dead_end" x="15000.00" y="540.00" incLanes="e54_0" intLanes="" shape="15000.00,536.80 15000.00,540.00"/>
    <junction id="b55" type="dead_end" x="15000.00" y="550.00" incLanes="e55_0" intLanes="" shape="15000.00,546.80 15000.00,550.00"/>
    <junction id="b56" type="dead_end" x="15000.00" y="560.00" incLanes="e56_0" intLanes="" shape="15000.00,556.80 15000.00,560.00"/>
    <junction id="b57" type="dead_end" x="15000.00" y="570.00" incLanes="e57_0" intLanes="" shape="15000.00,566.80 15000.00,570.00"/>
    <junction id="b58" type="dead_end" x="15000.00" y="580.00" incLanes="e58_0" intLanes="" shape="15000.00,576.80 15000.00,580.00"/>
    <junction id="b59" type="dead_end" x="15000.00" y="590.00" incLanes="e59_0" intLanes="" shape="15000.00,586.80 15000.00,590.00"/>
    <junction id="b6" type="dead_end" x="15000.00" y="60.00" incLanes="e6_0" intLanes="" shape="15000.00,56.80 15000.00,60.00"/>
    <junction id="b60" type="dead_end" x="15000.00" y="600.00" incLanes="e60_0" intLanes="" shape="15000.00,596.80 15000.00,600.00"/>
    <junction id="b61" type="dead_end" x="15000.00" y="610.00" incLanes="e61_0" intLanes="" shape="15000.00,606.80 15000.00,610.00"/>
    <junction id="b62" type="dead_end" x="15000.00" y="620.00" incLanes="e62_0" intLanes="" shape="15000.00,616.80 15000.00,620.00"/>
    <junction id="b63" type="dead_end" x="15000.00" y="630.00" incLanes="e63_0" intLanes="" shape="15000.00,626.80 15000.00,630.00"/>
    <junction id="b64" type="dead_end" x="15000.00" y="640.00" incLanes="e64_0" intLanes="" shape="15000.00,636.80 15000.00,640.00"/>
    <junction id="b65" type="dead_end" x="15000.00" y="650.00" incLanes="e65_0" intLanes="" shape="15000.00,646.80 15000.00,650.00"/>
    <junction id="b66" type="dead_end" x="15000.00" y="660.00" incLanes="e66_0" intLanes="" shape="15000.00,656.80 15000.00,660.00"/>
    <junction id="b67" type="dead_end" x="15000.00" y="670.00" incLanes="e67_0" intLanes="" shape="15000.00,666.80 15000.00,670.00"/>
    <junction id="b68" type="dead_end" x="15000.00" y="680.00" incLanes="e68_0" intLanes="" shape="15000.00,676.80 15000.00,680.00"/>
    <junction id="b69" type="dead_end" x="15000.00" y="690.00" incLanes="e69_0" intLanes="" shape="15000.00,686.80 15000.00,690.00"/>
    <junction id="b7" type="dead_end" x="15000.00" y="70.00" incLanes="e7_0" intLanes="" shape="15000.00,66.80 15000.00,70.00"/>
    <junction id="b70" type="dead_end" x="15000.00" y="700.00" incLanes="e70_0" intLanes="" shape="15000.00,696.80 15000.00,700.00"/>
    <junction id="b71" type="dead_end" x="15000.00" y="710.00" incLanes="e71_0" intLanes="" shape="15000.00,706.80 15000.00,710.00"/>
    <junction id="b72" type="dead_end" x="15000.00" y="720.00" incLanes="e72_0" intLanes="" shape="15000.00,716.80 15000.00,720.00"/>
    <junction id="b73" type="dead_end" x="15000.00" y="730.00" incLanes="e73_0" intLanes="" shape="15000.00,726.80 15000.00,730.00"/>
    <junction id="b74" type="dead_end" x="15000.00" y="740.00" incLanes="e74_0" intLanes="" shape="15000.00,736.80 15000.00,740.00"/>
    <junction id="b75" type="dead_end" x="15000.00" y="750.00" incLanes="e75_0" intLanes="" shape="15000.00,746.80 15000.00,750.00"/>
    <junction id="b76" type="dead_end" x="15000.00" y="760.00" incLanes="e76_0" intLanes="" shape="15000.00,756.80 15000.00,760.00"/>
    <junction id="b77" type="dead_end" x="15000.00" y="770.00" incLanes="e77_0" intLanes="" shape="15000.00,766.80 15000.00,770.00"/>
    <junction id="b78" type="dead_end" x="15000.00" y="780.00" incLanes="e78_0" intLanes="" shape="15000.00,776.80 15000.00,780.00"/>
    <junction id="b79" type="dead_end" x="15000.00" y="790.00" incLanes="e79_0" intLanes="" shape="15000.00,786.80 15000.00,790.00"/>
    <junction id="b8" type="dead_end" x="15000.00" y="80.00" incLanes="e8_0" intLanes="" shape="15000.00,76.80 15000.00,80.00"/>
    <junction id="b80" type="dead_end" x="15000.00" y="800.00" incLanes="e80_0" intLanes="" shape="15000.00,796.80 15000.00,800.00"/>
    <junction id="b81" type="dead_end" x="15000.00" y="810.00" incLanes="e81_0" intLanes="" shape="15000.00,806.80 15000.00,810.00"/>
    <junction id="b82" type="dead_end" x="15000.00" y="820.00" incLanes="e82_0" intLanes="" shape="15000.00,816.80 15000.00,820.00"/>
    <junction id="b83" type="dead_end" x="15000.00" y="830.00" incLanes="e83_0" intLanes="" shape="15000.00,826.80 15000.00,830.00"/>
    <junction id="b84" type="dead_end" x="15000.00" y="840.00" incLanes="e84_0" intLanes="" shape="15000.00,836.80 15000.00,840.00"/>
    <junction id="b85" type="dead_end" x="15000.00" y="850.00" incLanes="e85_0" intLanes="" shape="15000.00,846.80 15000.00,850.00"/>
    <junction id="b86" type="dead_end" x="15000.00" y="860.00" incLanes="e86_0" intLanes="" shape="15000.00,856.80 15000.00,860.00"/>
    <junction id="b87" type="dead_end" x="15000.00" y="870.00" incLanes="e87_0" intLanes="" shape="15000.00,866.80 15000.00,870.00"/>
    <junction id="b88" type="dead_end" x="15000.00" y="880.00" incLanes="e88_0" intLanes="" shape="15000.00,876.80 15000.00,880.00"/>
    <junction id="b89" type="dead_end" x="15000.00" y="890.00" incLanes="e89_0" intLanes="" shape="15000.00,886.80 15000.00,890.00"/>
    <junction id="b9" type="dead_end" x="15000.00" y="90.00" incLanes="e9_0" intLanes="" shape="15000.00,86.80 15000.00,90.00"/>
    <junction id="b90" type="dead_end" x="15000.00" y="900.00" incLanes="e90_0" intLanes="" shape="15000.00,896.80 15000.00,900.00"/>
    <junction id="b91" type="dead_end" x="15000.00" y="910.00" incLanes="e91_0" intLanes="" shape="15000.00,906.80 15000.00,910.00"/>
    <junction id="b92" type="dead_end" x="15000.00" y="920.00" incLanes="e92_0" intLanes="" shape="15000.00,916.80 15000.00,920.00"/>
    <junction id="b93" type="dead_end" x="15000.00" y="930.00" incLanes="e93_0" intLanes="" shape="15000.00,926.80 15000.00,930.00"/>
    <junction id="b94" type="dead_end" x="15000.00" y="940.00" incLanes="e94_0" intLanes="" shape="15000.00,936.80 15000.00,940.00"/>
    <junction id="b95" type="dead_end" x="15000.00" y="950.00" incLanes="e95_0" intLanes="" shape="15000.00,946.80 15000.00,950.00"/>
    <junction id="b96" type="dead_end" x="15000.00" y="960.00" incLanes="e96_0" intLanes="" shape="15000.00,956.80 15000.00,960.00"/>
    <junction id="b97" type="dead_end" x="15000.00" y="970.00" incLanes="e97_0" intLanes="" shape="15000.00,966.80 15000.00,970.00"/>
    <junction id="b98" type="dead_end" x="15000.00" y="980.00" incLanes="e98_0" intLanes="" shape="15000.00,976.80 15000.00,980.00"/>
    <junction id="b99" type="dead_end" x="15000.00" y="990.00" incLanes="e99_0" intLanes="" shape="15000.00,986.80 15000.00,990.00"/>

</net>
