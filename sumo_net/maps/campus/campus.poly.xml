<?xml version="1.0" encoding="UTF-8"?>
<!-- Campus buildings (static sensor occluders), placed in the blocks between paths
     with walls at least 15 m from every path centre line. -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <poly id="b1" type="building" color="190,175,160" fill="1" layer="-1" shape="172.3,53.1 113.1,54.9 75.0,70.2 75.0,195.0 215.0,195.0 215.0,70.2"/>
    <poly id="b2" type="building" color="214,200,180" fill="1" layer="-1" shape="347.1,75.0 245.0,75.0 245.0,194.1 347.1,188.1"/>
    <poly id="b3" type="building" color="180,170,160" fill="1" layer="-1" shape="444.3,216.2 469.4,212.5 469.4,75.0 373.1,75.0 373.1,186.6 404.9,184.7"/>
    <poly id="b4" type="building" color="204,187,170" fill="1" layer="-1" shape="495.4,208.7 590.6,194.7 590.6,75.0 495.4,75.0"/>
    <poly id="b5" type="building" color="190,175,160" fill="1" layer="-1" shape="765.5,75.0 616.6,75.0 616.6,207.8 633.1,217.1"/>
    <poly id="b6" type="building" color="214,200,180" fill="1" layer="-1" shape="245.0,345.0 389.0,345.0 422.6,237.3 395.1,215.3 245.0,224.1"/>
    <poly id="b7" type="building" color="180,170,160" fill="1" layer="-1" shape="451.5,245.5 420.4,345.0 575.0,345.0 575.0,227.4"/>
    <poly id="b8" type="building" color="204,187,170" fill="1" layer="-1" shape="605.0,352.1 613.1,357.6 672.4,285.1 627.5,248.4 605.0,235.7"/>
    <poly id="b9" type="building" color="190,175,160" fill="1" layer="-1" shape="763.2,359.3 692.5,301.6 634.7,372.3 637.8,374.4"/>
    <poly id="b10" type="building" color="214,200,180" fill="1" layer="-1" shape="386.2,495.0 443.2,495.0 443.2,375.0 265.5,375.0"/>
    <poly id="b11" type="building" color="180,170,160" fill="1" layer="-1" shape="625.4,433.0 620.2,398.7 585.4,375.0 469.2,375.0 469.2,495.0 488.8,495.0"/>
    <poly id="b12" type="building" color="204,187,170" fill="1" layer="-1" shape="651.2,403.0 655.6,432.0 785.0,495.9 785.0,386.9"/>
    <poly id="b13" type="building" color="190,175,160" fill="1" layer="-1" shape="505.2,643.4 616.5,632.3 601.0,477.1 506.9,519.7"/>
    <poly id="b14" type="building" color="214,200,180" fill="1" layer="-1" shape="642.4,629.7 682.8,625.6 775.4,524.6 641.7,458.6 626.0,465.7"/>
    <poly id="b15" type="building" color="180,170,160" fill="1" layer="-1" shape="323.4,645.3 358.6,650.0 358.6,525.0 248.9,525.0 272.7,628.4"/>
    <poly id="b16" type="building" color="204,187,170" fill="1" layer="-1" shape="475.2,647.2 476.8,525.0 384.6,525.0 384.6,653.0 438.8,653.0"/>
</additional>
