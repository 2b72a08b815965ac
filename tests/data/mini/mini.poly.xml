<?xml version="1.0" encoding="UTF-8"?>
<!-- Two buildings, one in each triangle of the square, walls >= 15 m from every path centre line. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <poly id="b1" type="building" color="204,187,170" fill="1" layer="-1" shape="95.0,65.0 135.0,65.0 135.0,100.0 125.0,100.0"/>
    <poly id="b2" type="building" color="190,175,160" fill="1" layer="-1" shape="65.0,95.0 105.0,135.0 65.0,135.0"/>
</additional>
