<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:10:59.166827+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/tmp/riskplan_netconvert_4l6r6cc4/with_lights.net.xml"/>
    </input>

    <output>
        <output-file value="town01_merge/town01_merge.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.discard-loaded value="true"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <rectangular-lane-cut value="1"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" rectangularLaneCut="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-0.06,-328.61,394.38,0.05" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=0 +lon_0=0 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <type id="driving" priority="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.65"/>

    <edge id=":11.0_0" function="internal">
        <lane id=":11.0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.00" shape="384.74,1.98 384.44,1.98"/>
    </edge>
    <edge id=":11.0_1" function="internal">
        <lane id=":11.0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.00" shape="384.44,-2.02 384.74,-2.02">
            <param key="signalID" value="362"/>
        </lane>
    </edge>
    <edge id=":110_0" function="internal">
        <lane id=":110_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.31" width="4.00" shape="102.69,2.05 101.38,2.05 99.38,2.05 91.72,2.05 81.38,2.04 80.75,2.04 79.38,2.04">
            <param key="signalID" value="369 364"/>
        </lane>
    </edge>
    <edge id=":110_1" function="internal">
        <lane id=":110_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.27" length="9.63" width="4.00" shape="102.69,2.05 101.38,2.05 97.23,2.05 95.97,1.96 94.71,1.68 93.50,1.22 93.22,1.06">
            <param key="signalID" value="369 364"/>
        </lane>
    </edge>
    <edge id=":110_6" function="internal">
        <lane id=":110_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.27" length="14.14" width="4.00" shape="93.22,1.06 92.38,0.59 91.42,-0.15 90.93,-0.62 90.12,-1.56 89.43,-2.65 88.91,-3.82 88.56,-5.06 88.40,-6.26 88.37,-6.87 88.37,-10.68 88.37,-11.24">
            <param key="signalID" value="369 364"/>
        </lane>
    </edge>
    <edge id=":110_2" function="internal">
        <lane id=":110_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.74" length="16.88" width="4.00" shape="92.37,-11.24 92.37,-8.34 92.38,-7.97 92.48,-7.16 92.67,-6.42 92.93,-5.70 93.29,-5.03 93.71,-4.39 94.25,-3.78 94.46,-3.58 95.09,-3.07 95.74,-2.68 96.43,-2.37 97.15,-2.14 97.89,-2.00 98.68,-1.95 101.38,-1.95 102.69,-1.95">
            <param key="signalID" value="370 376"/>
        </lane>
    </edge>
    <edge id=":110_3" function="internal">
        <lane id=":110_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.94" length="22.19" width="4.00" shape="92.37,-11.24 92.37,-10.68 92.37,-7.39 92.31,-6.32 92.08,-5.08 91.68,-3.88 91.12,-2.74 90.42,-1.68 89.59,-0.74 88.74,0.02 87.70,0.73 86.57,1.30 85.37,1.71 84.13,1.96 82.90,2.04 79.38,2.04">
            <param key="signalID" value="371 376"/>
        </lane>
    </edge>
    <edge id=":110_4" function="internal">
        <lane id=":110_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.51" length="15.92" width="4.00" shape="79.38,-1.96 82.47,-1.96 83.26,-2.00 84.01,-2.13 84.74,-2.35 85.44,-2.66 86.10,-3.04 86.70,-3.50 87.12,-3.91 87.56,-4.47 87.91,-5.08 88.16,-5.74 88.31,-6.43 88.37,-7.16 88.37,-10.67 88.37,-11.24">
            <param key="signalID" value="370"/>
        </lane>
    </edge>
    <edge id=":110_5" function="internal">
        <lane id=":110_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.31" width="4.00" shape="79.38,-1.96 80.75,-1.96 81.38,-1.96 91.72,-1.95 99.38,-1.95 101.38,-1.95 102.69,-1.95">
            <param key="signalID" value="369 371"/>
        </lane>
    </edge>
    <edge id=":143_0" function="internal">
        <lane id=":143_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.35" length="15.28" width="4.00" shape="334.71,-317.45 334.71,-319.76 334.66,-320.57 334.53,-321.34 334.32,-322.09 334.02,-322.81 333.65,-323.49 333.20,-324.15 332.79,-324.61 332.23,-325.14 331.62,-325.59 330.96,-325.97 330.26,-326.26 329.53,-326.46 328.75,-326.59 328.14,-326.61 325.72,-326.61">
            <param key="signalID" value="372"/>
        </lane>
    </edge>
    <edge id=":143_1" function="internal">
        <lane id=":143_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.79" length="21.50" width="4.00" shape="334.71,-317.45 334.71,-319.51 334.77,-320.68 334.96,-321.88 335.27,-323.05 335.71,-324.18 336.26,-325.25 336.92,-326.27 337.70,-327.21 338.61,-328.10 339.60,-328.85 340.67,-329.48 341.80,-329.97 342.99,-330.33 344.20,-330.55 345.33,-330.61 347.73,-330.61">
            <param key="signalID" value="372"/>
        </lane>
    </edge>
    <edge id=":143_2" function="internal">
        <lane id=":143_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.30" length="15.11" width="4.00" shape="347.73,-326.61 345.67,-326.61 344.78,-326.55 344.03,-326.40 343.29,-326.17 342.59,-325.86 341.93,-325.47 341.31,-325.00 340.69,-324.41 340.14,-323.73 339.71,-323.06 339.36,-322.35 339.08,-321.61 338.87,-320.85 338.75,-320.07 338.71,-319.24 338.71,-317.45">
            <param key="signalID" value="374"/>
        </lane>
    </edge>
    <edge id=":143_3" function="internal">
        <lane id=":143_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.01" width="4.00" shape="347.73,-326.61 345.74,-326.61 336.73,-326.61 327.74,-326.61 325.72,-326.61">
            <param key="signalID" value="374"/>
        </lane>
    </edge>
    <edge id=":143_4" function="internal">
        <lane id=":143_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.01" width="4.00" shape="325.72,-330.61 327.74,-330.61 336.73,-330.61 345.74,-330.61 347.73,-330.61">
            <param key="signalID" value="373 367"/>
        </lane>
    </edge>
    <edge id=":143_5" function="internal">
        <lane id=":143_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.85" length="7.43" width="4.00" shape="325.72,-330.61 328.72,-330.61 329.94,-330.53 331.17,-330.29 332.36,-329.90 333.00,-329.60">
            <param key="signalID" value="373 367"/>
        </lane>
    </edge>
    <edge id=":143_6" function="internal">
        <lane id=":143_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.85" length="14.34" width="4.00" shape="333.00,-329.60 333.49,-329.36 334.55,-328.67 335.44,-327.91 335.89,-327.46 336.64,-326.57 337.31,-325.54 337.86,-324.43 338.28,-323.27 338.56,-322.07 338.69,-320.91 338.71,-320.30 338.71,-317.45">
            <param key="signalID" value="373 367"/>
        </lane>
    </edge>
    <edge id=":15.13_0" function="internal">
        <lane id=":15.13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="-2.03,-9.96 -2.03,-9.96"/>
    </edge>
    <edge id=":15.13_1" function="internal">
        <lane id=":15.13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="1.97,-9.96 1.97,-9.96"/>
    </edge>
    <edge id=":171_0" function="internal">
        <lane id=":171_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.40" length="15.50" width="4.00" shape="101.39,-55.50 99.55,-55.50 98.79,-55.47 97.99,-55.35 97.22,-55.15 96.47,-54.88 95.75,-54.54 95.07,-54.13 94.42,-53.64 94.04,-53.29 93.54,-52.70 93.13,-52.08 92.81,-51.41 92.57,-50.71 92.43,-49.98 92.38,-49.21 92.38,-46.15">
            <param key="signalID" value="377 393"/>
        </lane>
    </edge>
    <edge id=":171_1" function="internal">
        <lane id=":171_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.73" length="21.24" width="4.00" shape="101.39,-55.50 98.86,-55.50 98.13,-55.52 96.96,-55.67 95.77,-55.95 94.62,-56.37 93.52,-56.92 92.49,-57.59 91.59,-58.33 91.06,-58.85 90.30,-59.76 89.62,-60.81 89.08,-61.94 88.69,-63.14 88.46,-64.37 88.38,-65.58 88.38,-68.15">
            <param key="signalID" value="375 393"/>
        </lane>
    </edge>
    <edge id=":171_2" function="internal">
        <lane id=":171_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.39" length="15.42" width="4.00" shape="92.38,-68.15 92.38,-64.43 92.39,-64.02 92.52,-63.28 92.74,-62.62 93.06,-62.01 93.47,-61.46 93.98,-60.95 94.37,-60.64 95.04,-60.23 95.73,-59.92 96.44,-59.69 97.18,-59.55 97.96,-59.50 101.39,-59.50">
            <param key="signalID" value="377 391"/>
        </lane>
    </edge>
    <edge id=":171_3" function="internal">
        <lane id=":171_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="92.38,-68.15 92.38,-66.15 92.38,-65.94 92.38,-57.15 92.38,-48.15 92.38,-46.15">
            <param key="signalID" value="375 391"/>
        </lane>
    </edge>
    <edge id=":171_4" function="internal">
        <lane id=":171_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="88.38,-46.15 88.38,-48.15 88.38,-57.15 88.38,-65.94 88.38,-66.15 88.38,-68.15">
            <param key="signalID" value="376 370"/>
        </lane>
    </edge>
    <edge id=":171_5" function="internal">
        <lane id=":171_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.89" length="7.56" width="4.00" shape="88.38,-46.15 88.38,-49.02 88.44,-50.21 88.65,-51.42 88.99,-52.59 89.39,-53.56">
            <param key="signalID" value="376 370"/>
        </lane>
    </edge>
    <edge id=":171_6" function="internal">
        <lane id=":171_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.89" length="14.40" width="4.00" shape="89.39,-53.56 89.46,-53.73 90.05,-54.80 90.73,-55.75 91.24,-56.35 92.10,-57.18 93.10,-57.93 94.20,-58.55 95.37,-59.02 96.59,-59.33 97.77,-59.48 98.40,-59.50 101.39,-59.50">
            <param key="signalID" value="376 370"/>
        </lane>
    </edge>
    <edge id=":194_0" function="internal">
        <lane id=":194_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.45" length="15.69" width="4.00" shape="334.79,-185.65 334.79,-188.34 334.74,-189.14 334.61,-189.90 334.39,-190.64 334.09,-191.35 333.71,-192.02 333.25,-192.65 332.78,-193.17 332.19,-193.68 331.56,-194.12 330.88,-194.49 330.16,-194.78 329.42,-194.99 328.65,-195.12 327.88,-195.16 325.67,-195.16">
            <param key="signalID" value="379"/>
        </lane>
    </edge>
    <edge id=":194_1" function="internal">
        <lane id=":194_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.51" width="4.00" shape="334.79,-185.65 334.79,-187.04 334.79,-187.65 334.78,-198.10 334.78,-205.65 334.77,-207.65 334.77,-209.16">
            <param key="signalID" value="380 379"/>
        </lane>
    </edge>
    <edge id=":194_2" function="internal">
        <lane id=":194_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.51" width="4.00" shape="338.77,-209.16 338.77,-207.65 338.78,-205.65 338.78,-198.10 338.79,-187.65 338.79,-187.04 338.79,-185.65">
            <param key="signalID" value="372 380"/>
        </lane>
    </edge>
    <edge id=":194_3" function="internal">
        <lane id=":194_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.06" length="8.48" width="4.00" shape="338.77,-209.16 338.77,-207.66 338.78,-204.89 338.76,-204.41 338.63,-203.24 338.32,-202.00 337.84,-200.82">
            <param key="signalID" value="372 380"/>
        </lane>
    </edge>
    <edge id=":194_6" function="internal">
        <lane id=":194_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.06" length="14.30" width="4.00" shape="337.84,-200.82 337.21,-199.72 336.43,-198.71 335.57,-197.87 335.03,-197.44 334.08,-196.78 333.01,-196.21 331.88,-195.75 330.70,-195.42 329.50,-195.22 328.31,-195.16 325.67,-195.16">
            <param key="signalID" value="372 380"/>
        </lane>
    </edge>
    <edge id=":194_4" function="internal">
        <lane id=":194_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.63" length="16.41" width="4.00" shape="325.67,-199.16 328.11,-199.16 328.92,-199.20 329.69,-199.33 330.45,-199.54 331.17,-199.83 331.87,-200.20 332.55,-200.66 332.82,-200.88 333.39,-201.44 333.84,-202.02 334.20,-202.66 334.48,-203.34 334.67,-204.05 334.77,-204.85 334.78,-205.12 334.77,-207.66 334.77,-209.16">
            <param key="signalID" value="385 378"/>
        </lane>
    </edge>
    <edge id=":194_5" function="internal">
        <lane id=":194_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.88" length="21.90" width="4.00" shape="325.67,-199.16 328.12,-199.16 329.32,-199.09 330.54,-198.87 331.73,-198.50 332.86,-197.99 333.92,-197.35 334.90,-196.58 335.78,-195.71 336.56,-194.73 337.21,-193.72 337.75,-192.65 338.19,-191.53 338.51,-190.37 338.71,-189.19 338.78,-188.07 338.79,-187.79 338.79,-185.65">
            <param key="signalID" value="385 378"/>
        </lane>
    </edge>
    <edge id=":20.15_0" function="internal">
        <lane id=":20.15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="4.00" shape="-1.99,-317.45 -1.99,-317.77"/>
    </edge>
    <edge id=":20.15_1" function="internal">
        <lane id=":20.15_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="4.00" shape="2.01,-317.77 2.01,-317.45"/>
    </edge>
    <edge id=":222_0" function="internal">
        <lane id=":222_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.47" length="15.75" width="4.00" shape="334.87,-46.42 334.87,-48.48 334.82,-49.29 334.69,-50.05 334.48,-50.80 334.18,-51.51 333.81,-52.19 333.36,-52.82 332.84,-53.40 332.23,-53.95 331.60,-54.39 330.92,-54.77 330.20,-55.07 329.45,-55.29 328.68,-55.42 327.86,-55.47 325.62,-55.47 325.16,-55.47">
            <param key="signalID" value="361 383"/>
        </lane>
    </edge>
    <edge id=":222_1" function="internal">
        <lane id=":222_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.61" width="4.00" shape="334.87,-46.42 334.87,-46.92 334.87,-48.42 334.86,-57.97 334.86,-66.42 334.86,-68.42 334.86,-69.03">
            <param key="signalID" value="361 383"/>
        </lane>
    </edge>
    <edge id=":222_2" function="internal">
        <lane id=":222_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.61" width="4.00" shape="338.86,-69.03 338.86,-68.42 338.86,-66.42 338.86,-57.97 338.87,-48.42 338.87,-46.92 338.87,-46.42">
            <param key="signalID" value="389 382"/>
        </lane>
    </edge>
    <edge id=":222_3" function="internal">
        <lane id=":222_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.03" length="7.61" width="4.00" shape="338.86,-69.03 338.86,-68.43 338.86,-65.90 338.80,-64.89 338.60,-63.67 338.25,-62.48 337.85,-61.57">
            <param key="signalID" value="389 382"/>
        </lane>
    </edge>
    <edge id=":222_6" function="internal">
        <lane id=":222_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.03" length="15.03" width="4.00" shape="337.85,-61.57 337.75,-61.34 337.12,-60.27 336.35,-59.28 335.48,-58.40 334.57,-57.67 333.56,-57.01 332.48,-56.46 331.35,-56.03 330.18,-55.72 328.99,-55.53 327.81,-55.47 325.63,-55.47 325.16,-55.47">
            <param key="signalID" value="389 382"/>
        </lane>
    </edge>
    <edge id=":222_4" function="internal">
        <lane id=":222_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.66" length="16.56" width="4.00" shape="325.16,-59.47 325.63,-59.47 328.29,-59.47 329.09,-59.52 329.86,-59.65 330.60,-59.86 331.32,-60.16 332.00,-60.53 332.68,-61.00 332.93,-61.21 333.48,-61.79 333.93,-62.38 334.29,-63.02 334.57,-63.71 334.75,-64.42 334.86,-65.23 334.86,-65.51 334.86,-68.43 334.86,-69.03">
            <param key="signalID" value="395 381"/>
        </lane>
    </edge>
    <edge id=":222_5" function="internal">
        <lane id=":222_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.84" length="21.70" width="4.00" shape="325.16,-59.47 326.96,-59.47 328.12,-59.41 329.30,-59.24 330.46,-58.95 331.58,-58.55 332.67,-58.03 333.69,-57.42 334.63,-56.73 335.32,-56.12 336.13,-55.27 336.87,-54.31 337.50,-53.28 338.02,-52.18 338.42,-51.04 338.70,-49.85 338.84,-48.69 338.87,-47.89 338.87,-46.42">
            <param key="signalID" value="395 381"/>
        </lane>
    </edge>
    <edge id=":255_0" function="internal">
        <lane id=":255_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.34" length="15.24" width="4.00" shape="101.42,-195.14 99.04,-195.14 98.71,-195.13 97.87,-195.05 97.09,-194.89 96.34,-194.65 95.61,-194.33 94.92,-193.94 94.22,-193.44 94.21,-193.43 93.63,-192.86 93.20,-192.29 92.86,-191.66 92.61,-191.00 92.46,-190.30 92.40,-189.56 92.40,-186.33">
            <param key="signalID" value="378 385"/>
        </lane>
    </edge>
    <edge id=":255_1" function="internal">
        <lane id=":255_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.77" length="21.43" width="4.00" shape="101.42,-195.14 99.67,-195.14 99.36,-195.15 98.24,-195.23 97.04,-195.44 95.88,-195.78 94.76,-196.24 93.70,-196.81 92.70,-197.49 91.84,-198.22 91.59,-198.46 90.83,-199.29 90.10,-200.29 89.50,-201.36 89.02,-202.49 88.68,-203.67 88.47,-204.88 88.40,-206.07 88.40,-208.33">
            <param key="signalID" value="378 384"/>
        </lane>
    </edge>
    <edge id=":255_2" function="internal">
        <lane id=":255_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.38" length="15.41" width="4.00" shape="92.40,-208.33 92.40,-205.73 92.42,-205.21 92.53,-204.41 92.72,-203.67 93.00,-202.95 93.35,-202.27 93.79,-201.64 94.31,-201.02 94.61,-200.74 95.25,-200.25 95.90,-199.86 96.59,-199.55 97.32,-199.33 98.06,-199.19 98.85,-199.14 101.42,-199.14">
            <param key="signalID" value="368 385"/>
        </lane>
    </edge>
    <edge id=":255_3" function="internal">
        <lane id=":255_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="92.40,-208.33 92.40,-206.89 92.40,-206.33 92.40,-197.33 92.40,-188.33 92.40,-186.33">
            <param key="signalID" value="368 384"/>
        </lane>
    </edge>
    <edge id=":255_4" function="internal">
        <lane id=":255_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="88.40,-186.33 88.40,-188.33 88.40,-197.33 88.40,-206.33 88.40,-206.89 88.40,-208.33">
            <param key="signalID" value="390 386"/>
        </lane>
    </edge>
    <edge id=":255_5" function="internal">
        <lane id=":255_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.80" length="7.32" width="4.00" shape="88.40,-186.33 88.40,-189.14 88.47,-190.35 88.70,-191.58 89.08,-192.77 89.42,-193.49">
            <param key="signalID" value="390 386"/>
        </lane>
    </edge>
    <edge id=":255_6" function="internal">
        <lane id=":255_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.80" length="14.22" width="4.00" shape="89.42,-193.49 89.61,-193.90 90.27,-194.96 91.00,-195.86 91.37,-196.25 92.24,-197.02 93.27,-197.73 94.39,-198.31 95.56,-198.74 96.78,-199.01 97.94,-199.13 98.38,-199.14 101.42,-199.14">
            <param key="signalID" value="390 386"/>
        </lane>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.60" width="4.00" shape="348.23,2.00 347.63,2.00 345.63,2.00 337.26,2.01 327.63,2.01 326.28,2.01 325.63,2.01">
            <param key="signalID" value="362"/>
        </lane>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.87" length="7.83" width="4.00" shape="348.23,2.00 347.63,2.00 344.96,2.00 343.76,1.93 342.54,1.71 341.35,1.34 340.56,0.99">
            <param key="signalID" value="362"/>
        </lane>
    </edge>
    <edge id=":26_6" function="internal">
        <lane id=":26_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.87" length="14.03" width="4.00" shape="340.56,0.99 340.22,0.84 339.16,0.20 338.25,-0.51 337.86,-0.85 337.07,-1.71 336.33,-2.73 335.74,-3.85 335.30,-5.03 335.01,-6.26 334.90,-7.42 334.90,-7.78 334.89,-10.79">
            <param key="signalID" value="362"/>
        </lane>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.52" length="15.96" width="4.00" shape="338.89,-10.79 338.90,-7.25 338.95,-6.52 339.10,-5.84 339.35,-5.19 339.70,-4.58 340.13,-4.03 340.74,-3.47 340.64,-3.55 341.36,-3.05 342.04,-2.68 342.76,-2.38 343.51,-2.17 344.28,-2.04 345.09,-2.00 347.63,-2.00 348.23,-2.00">
            <param key="signalID" value="383 361"/>
        </lane>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.81" length="21.61" width="4.00" shape="338.89,-10.79 338.90,-7.93 338.87,-7.22 338.70,-6.02 338.36,-4.80 337.86,-3.64 337.20,-2.55 336.41,-1.56 335.51,-0.71 334.79,-0.15 333.80,0.48 332.72,1.03 331.59,1.45 330.42,1.76 329.23,1.95 328.06,2.01 325.63,2.01">
            <param key="signalID" value="383 360"/>
        </lane>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.41" length="15.52" width="4.00" shape="325.63,-1.99 329.00,-1.99 329.85,-2.06 330.58,-2.22 331.29,-2.47 331.96,-2.81 332.59,-3.22 333.19,-3.74 333.74,-4.38 334.15,-5.00 334.47,-5.67 334.70,-6.37 334.84,-7.10 334.90,-7.87 334.89,-10.79">
            <param key="signalID" value="361"/>
        </lane>
    </edge>
    <edge id=":26_5" function="internal">
        <lane id=":26_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.60" width="4.00" shape="325.63,-1.99 326.28,-1.99 327.63,-1.99 337.26,-1.99 345.63,-2.00 347.63,-2.00 348.23,-2.00">
            <param key="signalID" value="360"/>
        </lane>
    </edge>
    <edge id=":278_0" function="internal">
        <lane id=":278_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.21" width="4.00" shape="334.83,-120.58 334.83,-123.06 334.77,-123.85 334.63,-124.58 334.40,-125.29 334.08,-125.97 333.68,-126.60 333.20,-127.19 332.75,-127.62 332.12,-128.11 331.44,-128.53 330.73,-128.88 329.98,-129.15 329.21,-129.35 328.42,-129.47 327.58,-129.52 325.64,-129.52">
            <param key="signalID" value="382 389"/>
        </lane>
    </edge>
    <edge id=":278_1" function="internal">
        <lane id=":278_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.09" width="4.00" shape="334.83,-120.58 334.83,-121.55 334.83,-122.58 334.82,-132.61 334.82,-140.58 334.81,-142.58 334.81,-143.67">
            <param key="signalID" value="382 388 389"/>
        </lane>
    </edge>
    <edge id=":278_2" function="internal">
        <lane id=":278_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.09" width="4.00" shape="338.81,-143.67 338.81,-142.58 338.82,-140.58 338.82,-132.61 338.83,-122.58 338.83,-121.55 338.83,-120.58">
            <param key="signalID" value="379 388"/>
        </lane>
    </edge>
    <edge id=":278_3" function="internal">
        <lane id=":278_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.03" length="7.87" width="4.00" shape="338.81,-143.67 338.81,-142.59 338.81,-140.48 338.75,-139.32 338.54,-138.12 338.21,-136.95 337.81,-135.94">
            <param key="signalID" value="379 388"/>
        </lane>
    </edge>
    <edge id=":278_6" function="internal">
        <lane id=":278_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.03" length="14.76" width="4.00" shape="337.81,-135.94 337.76,-135.82 337.19,-134.75 336.50,-133.74 335.71,-132.81 334.81,-131.98 333.82,-131.25 332.75,-130.63 331.62,-130.15 330.44,-129.80 329.23,-129.58 328.03,-129.52 325.64,-129.52">
            <param key="signalID" value="379 388"/>
        </lane>
    </edge>
    <edge id=":278_4" function="internal">
        <lane id=":278_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.64" length="16.46" width="4.00" shape="325.64,-133.52 328.22,-133.52 329.02,-133.57 329.77,-133.70 330.49,-133.92 331.19,-134.23 331.84,-134.62 332.47,-135.10 332.88,-135.50 333.39,-136.09 333.82,-136.74 334.19,-137.42 334.47,-138.15 334.67,-138.90 334.79,-139.68 334.82,-140.36 334.81,-142.59 334.81,-143.67">
            <param key="signalID" value="387 392"/>
        </lane>
    </edge>
    <edge id=":278_5" function="internal">
        <lane id=":278_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.81" length="21.57" width="4.00" shape="325.64,-133.52 328.40,-133.52 329.60,-133.45 330.82,-133.22 332.01,-132.85 333.14,-132.34 334.20,-131.70 335.15,-130.96 335.84,-130.29 336.62,-129.38 337.30,-128.36 337.86,-127.28 338.30,-126.14 338.61,-124.95 338.78,-123.77 338.83,-122.82 338.83,-120.58">
            <param key="signalID" value="387 392"/>
        </lane>
    </edge>
    <edge id=":3.13_0" function="internal">
        <lane id=":3.13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="11.03,2.02 11.03,2.02">
            <param key="signalID" value="371"/>
        </lane>
    </edge>
    <edge id=":3.13_1" function="internal">
        <lane id=":3.13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="11.03,-1.98 11.03,-1.98"/>
    </edge>
    <edge id=":306_0" function="internal">
        <lane id=":306_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.48" length="15.82" width="4.00" shape="101.42,-129.41 98.55,-129.41 98.10,-129.40 97.32,-129.28 96.61,-129.08 95.94,-128.79 95.30,-128.41 94.72,-127.95 94.19,-127.41 93.84,-126.97 93.40,-126.29 93.04,-125.58 92.76,-124.85 92.56,-124.08 92.43,-123.30 92.39,-122.48 92.39,-119.84">
            <param key="signalID" value="392 387"/>
        </lane>
    </edge>
    <edge id=":306_1" function="internal">
        <lane id=":306_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.76" length="21.38" width="4.00" shape="101.42,-129.41 97.98,-129.41 96.88,-129.48 95.65,-129.70 94.46,-130.08 93.32,-130.61 92.26,-131.28 91.29,-132.07 90.52,-132.89 89.78,-133.92 89.18,-135.05 88.74,-136.25 88.48,-137.50 88.39,-138.74 88.39,-141.84">
            <param key="signalID" value="390 387"/>
        </lane>
    </edge>
    <edge id=":306_2" function="internal">
        <lane id=":306_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.22" width="4.00" shape="92.39,-141.84 92.39,-139.00 92.45,-138.21 92.60,-137.50 92.85,-136.82 93.19,-136.18 93.62,-135.59 94.20,-134.98 94.11,-135.06 94.79,-134.53 95.43,-134.14 96.12,-133.82 96.84,-133.60 97.59,-133.46 98.37,-133.41 101.42,-133.41">
            <param key="signalID" value="386 392"/>
        </lane>
    </edge>
    <edge id=":306_3" function="internal">
        <lane id=":306_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="92.39,-141.84 92.39,-140.82 92.39,-139.84 92.39,-130.84 92.39,-121.84 92.39,-121.38 92.39,-119.84">
            <param key="signalID" value="386 390"/>
        </lane>
    </edge>
    <edge id=":306_4" function="internal">
        <lane id=":306_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.00" shape="88.39,-119.84 88.39,-121.38 88.39,-121.84 88.39,-130.84 88.39,-139.84 88.39,-140.82 88.39,-141.84">
            <param key="signalID" value="375 391"/>
        </lane>
    </edge>
    <edge id=":306_5" function="internal">
        <lane id=":306_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.87" length="7.08" width="4.00" shape="88.39,-119.84 88.39,-122.13 88.45,-123.31 88.63,-124.50 88.94,-125.66 89.36,-126.79">
            <param key="signalID" value="375 391"/>
        </lane>
    </edge>
    <edge id=":306_6" function="internal">
        <lane id=":306_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.87" length="14.79" width="4.00" shape="89.36,-126.79 89.90,-127.87 90.54,-128.89 91.23,-129.77 91.47,-130.04 92.28,-130.84 93.26,-131.60 94.32,-132.23 95.45,-132.74 96.63,-133.11 97.85,-133.34 99.03,-133.41 101.42,-133.41">
            <param key="signalID" value="375 391"/>
        </lane>
    </edge>
    <edge id=":332_0" function="internal">
        <lane id=":332_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.45" length="15.65" width="4.00" shape="154.02,-46.20 154.02,-49.25 153.97,-50.03 153.83,-50.78 153.60,-51.50 153.29,-52.18 152.90,-52.83 152.39,-53.48 152.24,-53.63 151.63,-54.17 151.00,-54.60 150.33,-54.95 149.63,-55.21 148.89,-55.39 148.07,-55.49 147.79,-55.49 144.99,-55.49">
            <param key="signalID" value="363 394"/>
        </lane>
    </edge>
    <edge id=":332_1" function="internal">
        <lane id=":332_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.85" length="21.83" width="4.00" shape="154.02,-46.20 154.02,-48.97 154.09,-50.18 154.31,-51.40 154.68,-52.59 155.19,-53.72 155.83,-54.78 156.59,-55.74 157.33,-56.51 158.27,-57.28 159.28,-57.95 160.36,-58.50 161.50,-58.94 162.67,-59.25 163.86,-59.43 164.96,-59.49 167.00,-59.49 167.17,-59.49">
            <param key="signalID" value="363 394"/>
        </lane>
    </edge>
    <edge id=":332_2" function="internal">
        <lane id=":332_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.43" length="15.62" width="4.00" shape="167.17,-55.49 167.00,-55.49 164.86,-55.49 164.25,-55.47 163.45,-55.35 162.69,-55.16 161.96,-54.89 161.26,-54.54 160.60,-54.12 159.97,-53.61 159.65,-53.29 159.15,-52.68 158.75,-52.05 158.44,-51.37 158.21,-50.66 158.07,-49.92 158.02,-49.14 158.02,-46.20">
            <param key="signalID" value="381 395"/>
        </lane>
    </edge>
    <edge id=":332_3" function="internal">
        <lane id=":332_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.18" width="4.00" shape="167.17,-55.49 166.99,-55.49 164.99,-55.49 156.19,-55.49 146.99,-55.49 145.20,-55.49 144.99,-55.49">
            <param key="signalID" value="381 395"/>
        </lane>
    </edge>
    <edge id=":332_4" function="internal">
        <lane id=":332_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.18" width="4.00" shape="144.99,-59.49 145.20,-59.49 146.99,-59.49 156.19,-59.49 164.99,-59.49 166.99,-59.49 167.17,-59.49">
            <param key="signalID" value="393 377"/>
        </lane>
    </edge>
    <edge id=":332_5" function="internal">
        <lane id=":332_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.89" length="7.36" width="4.00" shape="144.99,-59.49 147.71,-59.49 148.90,-59.43 150.12,-59.21 151.30,-58.86 152.20,-58.48">
            <param key="signalID" value="393 377"/>
        </lane>
    </edge>
    <edge id=":332_6" function="internal">
        <lane id=":332_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.89" length="14.60" width="4.00" shape="152.20,-58.48 152.43,-58.38 153.50,-57.76 154.43,-57.07 154.94,-56.62 155.76,-55.76 156.50,-54.75 157.11,-53.65 157.57,-52.47 157.87,-51.25 158.00,-50.08 158.02,-49.54 158.02,-46.20">
            <param key="signalID" value="393 377"/>
        </lane>
    </edge>
    <edge id=":5.20_0" function="internal">
        <lane id=":5.20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="4.00" shape="10.17,-326.54 9.85,-326.54">
            <param key="signalID" value="366"/>
        </lane>
    </edge>
    <edge id=":5.20_1" function="internal">
        <lane id=":5.20_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.00" shape="9.85,-330.54 10.17,-330.54"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.12" width="4.00" shape="168.08,2.04 166.96,2.04 164.96,2.04 157.11,2.04 146.96,2.05 146.14,2.05 144.96,2.05">
            <param key="signalID" value="360 365"/>
        </lane>
    </edge>
    <edge id=":54_1" function="internal">
        <lane id=":54_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.13" length="9.09" width="4.00" shape="168.08,2.04 166.96,2.04 163.19,2.04 161.93,1.96 160.67,1.68 159.47,1.22 159.15,1.05">
            <param key="signalID" value="360 365"/>
        </lane>
    </edge>
    <edge id=":54_6" function="internal">
        <lane id=":54_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.13" length="13.98" width="4.00" shape="159.15,1.05 158.34,0.60 157.35,-0.16 156.65,-0.84 155.87,-1.81 155.21,-2.88 154.69,-4.02 154.33,-5.23 154.12,-6.44 154.07,-7.40 154.07,-10.72 154.07,-11.02">
            <param key="signalID" value="360 365"/>
        </lane>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.73" length="16.80" width="4.00" shape="158.07,-11.02 158.07,-7.53 158.10,-6.94 158.22,-6.17 158.44,-5.45 158.74,-4.77 159.12,-4.13 159.59,-3.53 159.88,-3.23 160.47,-2.77 161.08,-2.42 161.74,-2.17 162.43,-2.01 163.16,-1.96 166.96,-1.96 168.08,-1.96">
            <param key="signalID" value="394 363"/>
        </lane>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.89" length="22.00" width="4.00" shape="158.07,-11.02 158.07,-10.72 158.07,-7.33 157.98,-6.12 157.71,-4.87 157.27,-3.67 156.66,-2.54 155.90,-1.51 155.09,-0.68 154.79,-0.42 153.89,0.27 152.83,0.90 151.69,1.40 150.51,1.76 149.29,1.98 148.09,2.04 144.96,2.05">
            <param key="signalID" value="394 364"/>
        </lane>
    </edge>
    <edge id=":54_4" function="internal">
        <lane id=":54_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.52" length="15.97" width="4.00" shape="144.96,-1.95 148.75,-1.95 149.20,-1.97 149.98,-2.09 150.68,-2.29 151.35,-2.59 151.98,-2.97 152.57,-3.45 152.79,-3.66 153.26,-4.26 153.61,-4.87 153.86,-5.52 154.01,-6.21 154.07,-6.94 154.07,-10.71 154.07,-11.02">
            <param key="signalID" value="363"/>
        </lane>
    </edge>
    <edge id=":54_5" function="internal">
        <lane id=":54_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.12" width="4.00" shape="144.96,-1.95 146.14,-1.95 146.96,-1.95 157.11,-1.96 164.96,-1.96 166.96,-1.96 168.08,-1.96">
            <param key="signalID" value="365 364"/>
        </lane>
    </edge>
    <edge id=":7.14_0" function="internal">
        <lane id=":7.14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="384.08,-326.61 384.08,-326.61"/>
    </edge>
    <edge id=":7.14_1" function="internal">
        <lane id=":7.14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="384.08,-330.61 384.08,-330.61">
            <param key="signalID" value="374"/>
        </lane>
    </edge>
    <edge id=":8.11_0" function="internal">
        <lane id=":8.11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="4.00" shape="392.38,-9.70 392.38,-10.00"/>
    </edge>
    <edge id=":8.11_1" function="internal">
        <lane id=":8.11_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.00" shape="396.38,-10.00 396.38,-9.70"/>
    </edge>
    <edge id=":8.14_0" function="internal">
        <lane id=":8.14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="396.35,-318.54 396.35,-318.54"/>
    </edge>
    <edge id=":8.14_1" function="internal">
        <lane id=":8.14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="392.35,-318.54 392.35,-318.54"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.18" length="14.60" width="4.00" shape="101.62,-326.59 101.47,-326.59 100.91,-326.57 100.07,-326.48 99.27,-326.32 98.48,-326.09 97.72,-325.79 97.00,-325.41 96.31,-324.98 95.66,-324.48 95.04,-323.90 94.69,-323.53 94.16,-322.87 93.71,-322.18 93.32,-321.46 93.00,-320.71 92.75,-319.93 92.57,-319.13 92.46,-318.31 92.42,-317.42 92.42,-317.30">
            <param key="signalID" value="367 373"/>
        </lane>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.98" width="4.00" shape="101.62,-326.59 99.41,-326.59 90.63,-326.58 81.41,-326.58 80.79,-326.58 79.64,-326.58">
            <param key="signalID" value="373 367"/>
        </lane>
    </edge>
    <edge id=":87_2" function="internal">
        <lane id=":87_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.98" width="4.00" shape="79.64,-330.58 80.79,-330.58 81.41,-330.58 90.63,-330.58 99.41,-330.59 101.62,-330.59">
            <param key="signalID" value="366"/>
        </lane>
    </edge>
    <edge id=":87_3" function="internal">
        <lane id=":87_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.58" length="5.20" width="4.00" shape="79.64,-330.58 79.91,-330.58 81.02,-330.52 82.20,-330.35 83.36,-330.06 84.49,-329.66 84.69,-329.56">
            <param key="signalID" value="366"/>
        </lane>
    </edge>
    <edge id=":87_6" function="internal">
        <lane id=":87_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.58" length="15.35" width="4.00" shape="84.69,-329.56 85.57,-329.15 86.59,-328.54 87.56,-327.84 88.41,-327.08 88.87,-326.60 89.60,-325.74 90.27,-324.78 90.87,-323.77 91.37,-322.71 91.77,-321.61 92.08,-320.47 92.29,-319.32 92.40,-318.19 92.42,-317.52 92.42,-317.30">
            <param key="signalID" value="366"/>
        </lane>
    </edge>
    <edge id=":87_4" function="internal">
        <lane id=":87_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.09" length="14.26" width="4.00" shape="88.42,-317.30 88.42,-317.41 88.38,-318.31 88.28,-319.13 88.10,-319.94 87.85,-320.72 87.53,-321.49 87.15,-322.22 86.71,-322.92 86.19,-323.60 85.93,-323.89 85.33,-324.49 84.70,-324.99 84.03,-325.43 83.31,-325.81 82.57,-326.11 81.80,-326.34 81.01,-326.49 80.15,-326.57 79.79,-326.58 79.64,-326.58">
            <param key="signalID" value="368 384"/>
        </lane>
    </edge>
    <edge id=":87_5" function="internal">
        <lane id=":87_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.66" length="20.88" width="4.00" shape="88.42,-317.30 88.42,-317.57 88.47,-318.67 88.63,-319.84 88.89,-320.99 89.26,-322.11 89.72,-323.20 90.28,-324.23 90.93,-325.22 91.64,-326.12 92.23,-326.75 93.08,-327.54 94.02,-328.26 95.01,-328.89 96.07,-329.43 97.16,-329.87 98.30,-330.20 99.46,-330.44 100.60,-330.56 101.38,-330.59 101.62,-330.59">
            <param key="signalID" value="368 384"/>
        </lane>
    </edge>

    <edge id="-0" from="11.0" to="26" priority="1" type="driving" shape="384.59,-0.02 348.23,0.00">
        <lane id="-0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.21" width="4.00" shape="384.44,1.98 348.23,2.00" type="driving"/>
    </edge>
    <edge id="-1" from="26" to="54" priority="1" type="driving" shape="325.63,0.01 290.58,0.03 168.08,0.04">
        <lane id="-1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="157.55" width="4.00" shape="325.63,2.01 290.58,2.03 168.08,2.04" type="driving"/>
    </edge>
    <edge id="-10" from="332" to="222" priority="1" type="driving" shape="167.17,-57.49 325.16,-57.47">
        <lane id="-10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="157.99" width="4.00" shape="167.17,-59.49 325.16,-59.47" type="driving"/>
    </edge>
    <edge id="-11" from="11.0" to="8.11" priority="1" type="driving" shape="384.59,-0.02 385.62,-0.02 386.62,-0.08 387.60,-0.25 388.56,-0.54 389.48,-0.93 390.35,-1.43 391.15,-2.02 391.84,-2.66 392.49,-3.42 393.06,-4.24 393.53,-5.12 393.90,-6.05 394.17,-7.01 394.33,-8.00 394.38,-8.97 394.38,-9.85">
        <lane id="-11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.36" width="4.00" shape="384.74,-2.02 385.56,-2.02 386.39,-2.07 387.14,-2.20 387.88,-2.42 388.59,-2.72 389.25,-3.11 389.87,-3.56 390.40,-4.05 390.91,-4.64 391.35,-5.29 391.71,-5.96 392.00,-6.69 392.21,-7.44 392.34,-8.21 392.38,-9.02 392.38,-9.70" type="driving"/>
    </edge>
    <edge id="-12" from="255" to="194" priority="1" type="driving" shape="101.42,-197.14 325.67,-197.16">
        <lane id="-12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.25" width="4.00" shape="101.42,-199.14 325.67,-199.16" type="driving"/>
    </edge>
    <edge id="-13" from="15.13" to="3.13" priority="1" type="driving" shape="-0.03,-9.96 -0.03,-8.58 0.03,-7.58 0.21,-6.60 0.51,-5.64 0.93,-4.73 1.45,-3.88 2.07,-3.10 2.75,-2.43 3.53,-1.81 4.37,-1.27 5.27,-0.82 6.20,-0.46 7.16,-0.20 8.15,-0.04 9.15,0.02 11.03,0.02">
        <lane id="-13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.07" width="4.00" shape="1.97,-9.96 1.97,-8.63 2.02,-7.82 2.16,-7.08 2.38,-6.36 2.70,-5.67 3.09,-5.03 3.56,-4.44 4.08,-3.93 4.70,-3.44 5.36,-3.01 6.08,-2.65 6.82,-2.36 7.58,-2.16 8.37,-2.03 9.21,-1.98 11.03,-1.98" type="driving"/>
    </edge>
    <edge id="-14" from="8.14" to="7.14" priority="1" type="driving" shape="394.35,-318.54 394.35,-319.71 394.29,-320.71 394.12,-321.69 393.83,-322.65 393.43,-323.56 392.92,-324.42 392.32,-325.22 391.62,-325.94 391.47,-326.08 390.69,-326.70 389.85,-327.24 388.96,-327.70 388.03,-328.07 387.07,-328.34 386.08,-328.52 385.09,-328.60 384.75,-328.61 384.08,-328.61">
        <lane id="-14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.23" width="4.00" shape="392.35,-318.54 392.35,-319.65 392.30,-320.48 392.17,-321.23 391.95,-321.96 391.65,-322.64 391.26,-323.31 390.80,-323.92 390.20,-324.53 389.52,-325.07 388.85,-325.51 388.13,-325.88 387.39,-326.17 386.62,-326.39 385.82,-326.54 384.95,-326.60 384.73,-326.61 384.08,-326.61" type="driving"/>
    </edge>
    <edge id="-15" from="15.13" to="20.15" priority="1" type="driving" shape="-0.03,-9.96 -0.06,-88.07 0.02,-240.85 0.01,-317.60">
        <lane id="-15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="307.49" width="4.00" shape="-2.03,-9.96 -2.06,-88.07 -1.98,-240.85 -1.99,-317.45" type="driving"/>
    </edge>
    <edge id="-16" from="26" to="222" priority="1" type="driving" shape="336.89,-10.79 336.87,-46.42">
        <lane id="-16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.63" width="4.00" shape="334.89,-10.79 334.87,-46.42" type="driving"/>
    </edge>
    <edge id="-17" from="222" to="278" priority="1" type="driving" shape="336.86,-69.03 336.83,-120.58">
        <lane id="-17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.55" width="4.00" shape="334.86,-69.03 334.83,-120.58" type="driving"/>
    </edge>
    <edge id="-18" from="278" to="194" priority="1" type="driving" shape="336.81,-143.67 336.79,-185.65">
        <lane id="-18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.98" width="4.00" shape="334.81,-143.67 334.79,-185.65" type="driving"/>
    </edge>
    <edge id="-19" from="194" to="143" priority="1" type="driving" shape="336.77,-209.16 336.71,-317.45">
        <lane id="-19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.29" width="4.00" shape="334.77,-209.16 334.71,-317.45" type="driving"/>
    </edge>
    <edge id="-2" from="54" to="110" priority="1" type="driving" shape="144.96,0.05 102.69,0.05">
        <lane id="-2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.27" width="4.00" shape="144.96,2.05 102.69,2.05" type="driving"/>
    </edge>
    <edge id="-20" from="5.20" to="20.15" priority="1" type="driving" shape="10.01,-328.54 9.36,-328.54 8.36,-328.48 7.38,-328.31 6.42,-328.03 5.50,-327.63 4.63,-327.14 3.82,-326.55 3.09,-325.87 2.62,-325.34 2.02,-324.54 1.49,-323.69 1.04,-322.79 0.67,-321.87 0.38,-320.91 0.17,-319.93 0.05,-318.94 0.01,-318.01 0.01,-317.60">
        <lane id="-20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.23" width="4.00" shape="9.85,-326.54 9.43,-326.54 8.59,-326.49 7.83,-326.36 7.10,-326.15 6.39,-325.84 5.71,-325.45 5.09,-325.00 4.51,-324.46 4.18,-324.09 3.67,-323.41 3.24,-322.71 2.86,-321.97 2.56,-321.21 2.32,-320.41 2.14,-319.60 2.04,-318.77 2.01,-317.95 2.01,-317.77" type="driving"/>
    </edge>
    <edge id="-21" from="110" to="171" priority="1" type="driving" shape="90.37,-11.24 90.38,-46.15">
        <lane id="-21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.91" width="4.00" shape="88.37,-11.24 88.38,-46.15" type="driving"/>
    </edge>
    <edge id="-22" from="171" to="306" priority="1" type="driving" shape="90.38,-68.15 90.39,-119.84">
        <lane id="-22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.69" width="4.00" shape="88.38,-68.15 88.39,-119.84" type="driving"/>
    </edge>
    <edge id="-23" from="306" to="255" priority="1" type="driving" shape="90.39,-141.84 90.40,-186.33">
        <lane id="-23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.49" width="4.00" shape="88.39,-141.84 88.40,-186.33" type="driving"/>
    </edge>
    <edge id="-24" from="255" to="87" priority="1" type="driving" shape="90.40,-208.33 90.42,-317.30">
        <lane id="-24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.97" width="4.00" shape="88.40,-208.33 88.42,-317.30" type="driving"/>
    </edge>
    <edge id="-25" from="54" to="332" priority="1" type="driving" shape="156.07,-11.02 156.02,-46.20">
        <lane id="-25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.18" width="4.00" shape="154.07,-11.02 154.02,-46.20" type="driving"/>
    </edge>
    <edge id="-3" from="110" to="3.13" priority="1" type="driving" shape="79.38,0.04 11.03,0.02">
        <lane id="-3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.35" width="4.00" shape="79.38,2.04 11.03,2.02" type="driving"/>
    </edge>
    <edge id="-4" from="306" to="278" priority="1" type="driving" shape="101.42,-131.41 325.64,-131.52">
        <lane id="-4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.22" width="4.00" shape="101.42,-133.41 325.64,-133.52" type="driving"/>
    </edge>
    <edge id="-5" from="5.20" to="87" priority="1" type="driving" shape="10.01,-328.54 79.64,-328.58">
        <lane id="-5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.47" width="4.00" shape="10.17,-330.54 79.64,-330.58" type="driving"/>
    </edge>
    <edge id="-6" from="87" to="143" priority="1" type="driving" shape="101.62,-328.59 290.53,-328.61 325.72,-328.61">
        <lane id="-6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.10" width="4.00" shape="101.62,-330.59 290.53,-330.61 325.72,-330.61" type="driving"/>
    </edge>
    <edge id="-7" from="143" to="7.14" priority="1" type="driving" shape="347.73,-328.61 384.08,-328.61">
        <lane id="-7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.35" width="4.00" shape="347.73,-330.61 384.08,-330.61" type="driving"/>
    </edge>
    <edge id="-8" from="8.14" to="8.11" priority="1" type="driving" shape="394.35,-318.54 394.32,-241.32 394.29,-87.36 394.38,-9.85">
        <lane id="-8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="308.53" width="4.00" shape="396.35,-318.54 396.32,-241.32 396.29,-87.36 396.38,-10.00" type="driving"/>
    </edge>
    <edge id="-9" from="171" to="332" priority="1" type="driving" shape="101.39,-57.50 144.99,-57.49">
        <lane id="-9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.60" width="4.00" shape="101.39,-59.50 144.99,-59.49" type="driving"/>
    </edge>
    <edge id="0" from="26" to="11.0" priority="1" type="driving" shape="348.23,0.00 384.59,-0.02">
        <lane id="0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.21" width="4.00" shape="348.23,-2.00 384.44,-2.02" type="driving"/>
    </edge>
    <edge id="1" from="54" to="26" priority="1" type="driving" shape="168.08,0.04 290.58,0.03 325.63,0.01">
        <lane id="1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="157.55" width="4.00" shape="168.08,-1.96 290.58,-1.97 325.63,-1.99" type="driving"/>
    </edge>
    <edge id="10" from="222" to="332" priority="1" type="driving" shape="325.16,-57.47 167.17,-57.49">
        <lane id="10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="157.99" width="4.00" shape="325.16,-55.47 167.17,-55.49" type="driving"/>
    </edge>
    <edge id="11" from="8.11" to="11.0" priority="1" type="driving" shape="394.38,-9.85 394.38,-8.97 394.33,-8.00 394.17,-7.01 393.90,-6.05 393.53,-5.12 393.06,-4.24 392.49,-3.42 391.84,-2.66 391.15,-2.02 390.35,-1.43 389.48,-0.93 388.56,-0.54 387.60,-0.25 386.62,-0.08 385.62,-0.02 384.59,-0.02">
        <lane id="11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.65" width="4.00" shape="396.38,-9.70 396.38,-8.92 396.32,-7.79 396.13,-6.58 395.80,-5.41 395.35,-4.28 394.77,-3.19 394.08,-2.20 393.28,-1.27 392.43,-0.48 391.45,0.25 390.37,0.86 389.24,1.34 388.06,1.70 386.85,1.91 385.68,1.98 384.74,1.98" type="driving"/>
    </edge>
    <edge id="12" from="194" to="255" priority="1" type="driving" shape="325.67,-197.16 101.42,-197.14">
        <lane id="12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.25" width="4.00" shape="325.67,-195.16 101.42,-195.14" type="driving"/>
    </edge>
    <edge id="13" from="3.13" to="15.13" priority="1" type="driving" shape="11.03,0.02 9.15,0.02 8.15,-0.04 7.16,-0.20 6.20,-0.46 5.27,-0.82 4.37,-1.27 3.53,-1.81 2.75,-2.43 2.07,-3.10 1.45,-3.88 0.93,-4.73 0.51,-5.64 0.21,-6.60 0.03,-7.58 -0.03,-8.58 -0.03,-9.96">
        <lane id="13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.36" width="4.00" shape="11.03,2.02 9.11,2.02 7.93,1.95 6.74,1.76 5.58,1.44 4.46,1.01 3.38,0.47 2.37,-0.18 1.42,-0.93 0.58,-1.76 -0.19,-2.73 -0.84,-3.79 -1.36,-4.92 -1.74,-6.12 -1.96,-7.34 -2.03,-8.53 -2.03,-9.96" type="driving"/>
    </edge>
    <edge id="14" from="7.14" to="8.14" priority="1" type="driving" shape="384.08,-328.61 384.75,-328.61 385.09,-328.60 386.08,-328.52 387.07,-328.34 388.03,-328.07 388.96,-327.70 389.85,-327.24 390.69,-326.70 391.47,-326.08 391.62,-325.94 392.32,-325.22 392.92,-324.42 393.43,-323.56 393.83,-322.65 394.12,-321.69 394.29,-320.71 394.35,-319.71 394.35,-318.54">
        <lane id="14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.52" width="4.00" shape="384.08,-330.61 384.77,-330.61 385.23,-330.60 386.34,-330.50 387.52,-330.29 388.67,-329.97 389.79,-329.52 390.85,-328.97 391.85,-328.33 392.74,-327.63 393.04,-327.35 393.84,-326.52 394.58,-325.53 395.21,-324.48 395.71,-323.34 396.07,-322.15 396.28,-320.94 396.35,-319.77 396.35,-318.54" type="driving"/>
    </edge>
    <edge id="15" from="20.15" to="15.13" priority="1" type="driving" shape="0.01,-317.60 0.02,-240.85 -0.06,-88.07 -0.03,-9.96">
        <lane id="15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="307.48" width="4.00" shape="2.01,-317.45 2.02,-240.85 1.94,-88.07 1.97,-9.96" type="driving"/>
    </edge>
    <edge id="16" from="222" to="26" priority="1" type="driving" shape="336.87,-46.42 336.89,-10.79">
        <lane id="16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.63" width="4.00" shape="338.87,-46.42 338.89,-10.79" type="driving"/>
    </edge>
    <edge id="17" from="278" to="222" priority="1" type="driving" shape="336.83,-120.58 336.86,-69.03">
        <lane id="17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.55" width="4.00" shape="338.83,-120.58 338.86,-69.03" type="driving"/>
    </edge>
    <edge id="18" from="194" to="278" priority="1" type="driving" shape="336.79,-185.65 336.81,-143.67">
        <lane id="18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.98" width="4.00" shape="338.79,-185.65 338.81,-143.67" type="driving"/>
    </edge>
    <edge id="19" from="143" to="194" priority="1" type="driving" shape="336.71,-317.45 336.77,-209.16">
        <lane id="19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.29" width="4.00" shape="338.71,-317.45 338.77,-209.16" type="driving"/>
    </edge>
    <edge id="2" from="110" to="54" priority="1" type="driving" shape="102.69,0.05 144.96,0.05">
        <lane id="2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.27" width="4.00" shape="102.69,-1.95 144.96,-1.95" type="driving"/>
    </edge>
    <edge id="20" from="20.15" to="5.20" priority="1" type="driving" shape="0.01,-317.60 0.01,-318.01 0.05,-318.94 0.17,-319.93 0.38,-320.91 0.67,-321.87 1.04,-322.79 1.49,-323.69 2.02,-324.54 2.62,-325.34 3.09,-325.87 3.82,-326.55 4.63,-327.14 5.50,-327.63 6.42,-328.03 7.38,-328.31 8.36,-328.48 9.36,-328.54 10.01,-328.54">
        <lane id="20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.52" width="4.00" shape="-1.99,-317.77 -1.99,-318.07 -1.94,-319.11 -1.80,-320.26 -1.56,-321.41 -1.22,-322.53 -0.78,-323.61 -0.26,-324.67 0.37,-325.67 1.06,-326.59 1.67,-327.28 2.55,-328.10 3.55,-328.83 4.61,-329.42 5.74,-329.91 6.93,-330.26 8.13,-330.47 9.29,-330.54 9.85,-330.54" type="driving"/>
    </edge>
    <edge id="21" from="171" to="110" priority="1" type="driving" shape="90.38,-46.15 90.37,-11.24">
        <lane id="21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.91" width="4.00" shape="92.38,-46.15 92.37,-11.24" type="driving"/>
    </edge>
    <edge id="22" from="306" to="171" priority="1" type="driving" shape="90.39,-119.84 90.38,-68.15">
        <lane id="22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.69" width="4.00" shape="92.39,-119.84 92.38,-68.15" type="driving"/>
    </edge>
    <edge id="23" from="255" to="306" priority="1" type="driving" shape="90.40,-186.33 90.39,-141.84">
        <lane id="23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.49" width="4.00" shape="92.40,-186.33 92.39,-141.84" type="driving"/>
    </edge>
    <edge id="24" from="87" to="255" priority="1" type="driving" shape="90.42,-317.30 90.40,-208.33">
        <lane id="24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.97" width="4.00" shape="92.42,-317.30 92.40,-208.33" type="driving"/>
    </edge>
    <edge id="25" from="332" to="54" priority="1" type="driving" shape="156.02,-46.20 156.07,-11.02">
        <lane id="25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.18" width="4.00" shape="158.02,-46.20 158.07,-11.02" type="driving"/>
    </edge>
    <edge id="3" from="3.13" to="110" priority="1" type="driving" shape="11.03,0.02 79.38,0.04">
        <lane id="3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.35" width="4.00" shape="11.03,-1.98 79.38,-1.96" type="driving"/>
    </edge>
    <edge id="4" from="278" to="306" priority="1" type="driving" shape="325.64,-131.52 101.42,-131.41">
        <lane id="4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.22" width="4.00" shape="325.64,-129.52 101.42,-129.41" type="driving"/>
    </edge>
    <edge id="5" from="87" to="5.20" priority="1" type="driving" shape="79.64,-328.58 10.01,-328.54">
        <lane id="5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.47" width="4.00" shape="79.64,-326.58 10.17,-326.54" type="driving"/>
    </edge>
    <edge id="6" from="143" to="87" priority="1" type="driving" shape="325.72,-328.61 290.53,-328.61 101.62,-328.59">
        <lane id="6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="224.10" width="4.00" shape="325.72,-326.61 290.53,-326.61 101.62,-326.59" type="driving"/>
    </edge>
    <edge id="7" from="7.14" to="143" priority="1" type="driving" shape="384.08,-328.61 347.73,-328.61">
        <lane id="7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.35" width="4.00" shape="384.08,-326.61 347.73,-326.61" type="driving"/>
    </edge>
    <edge id="8" from="8.11" to="8.14" priority="1" type="driving" shape="394.38,-9.85 394.29,-87.36 394.32,-241.32 394.35,-318.54">
        <lane id="8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="308.54" width="4.00" shape="392.38,-10.00 392.29,-87.36 392.32,-241.32 392.35,-318.54" type="driving"/>
    </edge>
    <edge id="9" from="332" to="171" priority="1" type="driving" shape="144.99,-57.49 101.39,-57.50">
        <lane id="9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.60" width="4.00" shape="144.99,-55.49 101.39,-55.50" type="driving"/>
    </edge>

    <junction id="11.0" type="priority" x="384.59" y="-0.02" incLanes="11_0 0_0" intLanes=":11.0_0_0 :11.0_1_0" shape="384.74,3.98 384.76,-4.02 384.44,-4.02 384.44,3.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="110" type="priority" x="91.04" y="-5.60" incLanes="-2_0 21_0 3_0" intLanes=":110_0_0 :110_6_0 :110_2_0 :110_3_0 :110_4_0 :110_5_0" shape="102.69,4.05 102.69,-3.95 100.15,-4.15 98.07,-4.76 96.45,-5.77 95.29,-7.19 94.60,-9.01 94.37,-11.24 86.37,-11.24 86.18,-9.02 85.59,-7.20 84.62,-5.78 83.26,-4.77 81.52,-4.16 79.38,-3.96 79.38,4.04">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="143" type="priority" x="336.72" y="-323.03" incLanes="-19_0 7_0 -6_0" intLanes=":143_0_0 :143_1_0 :143_2_0 :143_3_0 :143_4_0 :143_6_0" shape="332.71,-317.45 340.71,-317.45 340.90,-319.64 341.49,-321.43 342.46,-322.82 343.83,-323.81 345.58,-324.41 347.73,-324.61 347.73,-332.61 325.72,-332.61 325.72,-324.61 327.85,-324.41 329.60,-323.81 330.96,-322.82 331.93,-321.43 332.51,-319.64">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="15.13" type="priority" x="-0.03" y="-9.96" incLanes="13_0 15_0" intLanes=":15.13_0_0 :15.13_1_0" shape="-4.03,-9.96 3.97,-9.95 -4.03,-9.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="171" type="priority" x="95.88" y="-57.15" incLanes="9_0 22_0 -21_0" intLanes=":171_0_0 :171_1_0 :171_2_0 :171_3_0 :171_4_0 :171_6_0" shape="101.39,-53.50 101.39,-61.50 99.25,-61.69 97.50,-62.24 96.13,-63.16 95.16,-64.46 94.57,-66.12 94.38,-68.15 86.38,-68.15 86.38,-46.15 94.38,-46.15 94.58,-48.40 95.16,-50.23 96.13,-51.66 97.50,-52.68 99.25,-53.30">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="194" type="priority" x="331.23" y="-197.40" incLanes="-18_0 19_0 -12_0" intLanes=":194_0_0 :194_1_0 :194_2_0 :194_6_0 :194_4_0 :194_5_0" shape="332.79,-185.65 340.79,-185.65 340.77,-209.16 332.77,-209.16 332.57,-206.71 331.98,-204.71 331.00,-203.16 329.62,-202.05 327.84,-201.38 325.67,-201.16 325.67,-193.16 327.84,-192.95 329.62,-192.33 331.01,-191.28 332.00,-189.82 332.59,-187.94">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="20.15" type="priority" x="0.01" y="-317.60" incLanes="-15_0 -20_0" intLanes=":20.15_0_0 :20.15_1_0" shape="-3.99,-317.44 4.01,-317.45 4.01,-317.77 -3.99,-317.80">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="222" type="priority" x="331.02" y="-57.72" incLanes="-16_0 17_0 -10_0" intLanes=":222_0_0 :222_1_0 :222_2_0 :222_6_0 :222_4_0 :222_5_0" shape="332.87,-46.42 340.87,-46.42 340.86,-69.03 332.86,-69.03 332.65,-66.72 332.01,-64.83 330.94,-63.36 329.44,-62.31 327.51,-61.68 325.16,-61.47 325.16,-53.47 327.51,-53.27 329.44,-52.69 330.94,-51.71 332.01,-50.34 332.65,-48.57">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="255" type="priority" x="95.91" y="-197.33" incLanes="12_0 24_0 -23_0" intLanes=":255_0_0 :255_1_0 :255_2_0 :255_3_0 :255_4_0 :255_6_0" shape="101.42,-193.14 101.42,-201.14 99.27,-201.34 97.52,-201.94 96.15,-202.94 95.18,-204.33 94.59,-206.13 94.40,-208.33 86.40,-208.33 86.40,-186.33 94.40,-186.33 94.60,-188.41 95.18,-190.11 96.16,-191.44 97.52,-192.38 99.28,-192.95">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="26" type="priority" x="336.93" y="-5.39" incLanes="-0_0 16_0 1_0" intLanes=":26_0_0 :26_6_0 :26_2_0 :26_3_0 :26_4_0 :26_5_0" shape="348.23,4.00 348.23,-4.00 345.99,-4.19 344.15,-4.75 342.73,-5.70 341.71,-7.02 341.09,-8.72 340.89,-10.79 332.89,-10.79 332.69,-8.71 332.08,-7.01 331.08,-5.69 329.66,-4.75 327.85,-4.18 325.63,-3.99 325.63,4.01">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="278" type="priority" x="331.23" y="-132.12" incLanes="-17_0 18_0 -4_0" intLanes=":278_0_0 :278_1_0 :278_2_0 :278_6_0 :278_4_0 :278_5_0" shape="332.83,-120.58 340.83,-120.58 340.81,-143.67 332.81,-143.67 332.61,-141.18 332.01,-139.14 331.02,-137.56 329.62,-136.43 327.83,-135.75 325.64,-135.52 325.64,-127.52 327.84,-127.33 329.63,-126.75 331.03,-125.79 332.03,-124.44 332.63,-122.70">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="3.13" type="priority" x="11.03" y="0.02" incLanes="-3_0 -13_0" intLanes=":3.13_0_0 :3.13_1_0" shape="11.03,4.02 11.03,-3.98 11.03,4.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="306" type="priority" x="95.91" y="-130.84" incLanes="4_0 23_0 -22_0" intLanes=":306_0_0 :306_1_0 :306_2_0 :306_3_0 :306_4_0 :306_6_0" shape="101.42,-127.41 101.42,-135.41 99.27,-135.59 97.51,-136.12 96.15,-137.02 95.17,-138.27 94.58,-139.87 94.39,-141.84 86.39,-141.84 86.39,-119.84 94.39,-119.84 94.59,-122.15 95.17,-124.04 96.15,-125.52 97.52,-126.57 99.27,-127.20">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="332" type="priority" x="156.08" y="-51.84" incLanes="-25_0 10_0 -9_0" intLanes=":332_0_0 :332_1_0 :332_2_0 :332_3_0 :332_4_0 :332_6_0" shape="152.02,-46.19 160.02,-46.21 160.22,-48.43 160.81,-50.25 161.80,-51.67 163.19,-52.68 164.98,-53.29 167.17,-53.49 167.17,-61.49 144.99,-61.49 144.99,-53.49 147.13,-53.29 148.89,-52.68 150.26,-51.67 151.23,-50.25 151.82,-48.42">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="5.20" type="priority" x="10.01" y="-328.54" incLanes="5_0 20_0" intLanes=":5.20_0_0 :5.20_1_0" shape="10.17,-324.54 10.17,-332.54 9.85,-332.54 9.81,-324.54">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="54" type="priority" x="156.52" y="-5.49" incLanes="-1_0 25_0 2_0" intLanes=":54_0_0 :54_6_0 :54_2_0 :54_3_0 :54_4_0 :54_5_0" shape="168.08,4.04 168.08,-3.96 165.64,-4.16 163.63,-4.74 162.08,-5.73 160.96,-7.10 160.30,-8.87 160.07,-11.03 152.07,-11.01 151.88,-8.86 151.28,-7.09 150.30,-5.72 148.91,-4.73 147.14,-4.15 144.96,-3.95 144.96,4.05">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="7.14" type="priority" x="384.08" y="-328.61" incLanes="-14_0 -7_0" intLanes=":7.14_0_0 :7.14_1_0" shape="384.08,-324.61 384.08,-332.61 384.08,-324.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="8.11" type="priority" x="394.38" y="-9.85" incLanes="-11_0 -8_0" intLanes=":8.11_0_0 :8.11_1_0" shape="390.38,-9.70 398.38,-9.68 398.38,-10.01 390.38,-10.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="8.14" type="priority" x="394.35" y="-318.54" incLanes="14_0 8_0" intLanes=":8.14_0_0 :8.14_1_0" shape="398.35,-318.54 390.35,-318.55 398.35,-318.54">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="87" type="priority" x="90.63" y="-322.94" incLanes="6_0 -5_0 -24_0" intLanes=":87_0_0 :87_1_0 :87_2_0 :87_6_0 :87_4_0 :87_5_0" shape="101.62,-324.59 101.62,-332.59 79.64,-332.58 79.64,-324.58 81.71,-324.38 83.41,-323.77 84.73,-322.76 85.67,-321.35 86.23,-319.53 86.42,-317.30 94.42,-317.30 94.62,-319.53 95.22,-321.35 96.22,-322.77 97.62,-323.78 99.42,-324.39">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":110_6_0" type="internal" x="93.22" y="1.06" incLanes=":110_1_0 3_0" intLanes=":110_3_0 :110_4_0 :110_5_0"/>
    <junction id=":143_6_0" type="internal" x="333.00" y="-329.60" incLanes=":143_5_0 7_0" intLanes=":143_1_0 :143_2_0 :143_3_0"/>
    <junction id=":171_6_0" type="internal" x="89.39" y="-53.56" incLanes=":171_5_0 22_0" intLanes=":171_1_0 :171_2_0 :171_3_0"/>
    <junction id=":194_6_0" type="internal" x="337.84" y="-200.82" incLanes=":194_3_0 -18_0" intLanes=":194_0_0 :194_1_0 :194_5_0"/>
    <junction id=":222_6_0" type="internal" x="337.85" y="-61.57" incLanes=":222_3_0 -16_0" intLanes=":222_0_0 :222_1_0 :222_5_0"/>
    <junction id=":255_6_0" type="internal" x="89.42" y="-193.49" incLanes=":255_5_0 24_0" intLanes=":255_1_0 :255_2_0 :255_3_0"/>
    <junction id=":26_6_0" type="internal" x="340.56" y="0.99" incLanes=":26_1_0 1_0" intLanes=":26_3_0 :26_4_0 :26_5_0"/>
    <junction id=":278_6_0" type="internal" x="337.81" y="-135.94" incLanes=":278_3_0 -17_0" intLanes=":278_0_0 :278_1_0 :278_5_0"/>
    <junction id=":306_6_0" type="internal" x="89.36" y="-126.79" incLanes=":306_5_0 23_0" intLanes=":306_1_0 :306_2_0 :306_3_0"/>
    <junction id=":332_6_0" type="internal" x="152.20" y="-58.48" incLanes=":332_5_0 10_0" intLanes=":332_1_0 :332_2_0 :332_3_0"/>
    <junction id=":54_6_0" type="internal" x="159.15" y="1.05" incLanes=":54_1_0 2_0" intLanes=":54_3_0 :54_4_0 :54_5_0"/>
    <junction id=":87_6_0" type="internal" x="84.69" y="-329.56" incLanes=":87_3_0 6_0" intLanes=":87_0_0 :87_1_0 :87_5_0"/>

    <connection from="-0" to="-1" fromLane="0" toLane="0" shape="348.23,2.00 347.63,2.00 345.63,2.00 337.26,2.01 327.63,2.01 326.28,2.01 325.63,2.01" via=":26_0_0" dir="s" state="M">
        <param key="signalID" value="362"/>
    </connection>
    <connection from="-0" to="-16" fromLane="0" toLane="0" shape="348.23,2.00 347.63,2.00 344.96,2.00 343.76,1.93 342.54,1.71 341.35,1.34 340.22,0.84 339.16,0.20 338.25,-0.51 337.86,-0.85 337.07,-1.71 336.33,-2.73 335.74,-3.85 335.30,-5.03 335.01,-6.26 334.90,-7.42 334.90,-7.78 334.89,-10.79" via=":26_1_0" dir="l" state="m">
        <param key="signalID" value="362"/>
    </connection>
    <connection from="-1" to="-2" fromLane="0" toLane="0" shape="168.08,2.04 166.96,2.04 164.96,2.04 157.11,2.04 146.96,2.05 146.14,2.05 144.96,2.05" via=":54_0_0" dir="s" state="M">
        <param key="signalID" value="360 365"/>
    </connection>
    <connection from="-1" to="-25" fromLane="0" toLane="0" shape="168.08,2.04 166.96,2.04 163.19,2.04 161.93,1.96 160.67,1.68 159.47,1.22 158.34,0.60 157.35,-0.16 156.65,-0.84 155.87,-1.81 155.21,-2.88 154.69,-4.02 154.33,-5.23 154.12,-6.44 154.07,-7.40 154.07,-10.72 154.07,-11.02" via=":54_1_0" dir="l" state="m">
        <param key="signalID" value="360 365"/>
    </connection>
    <connection from="-10" to="-17" fromLane="0" toLane="0" shape="325.16,-59.47 325.63,-59.47 328.29,-59.47 329.09,-59.52 329.86,-59.65 330.60,-59.86 331.32,-60.16 332.00,-60.53 332.68,-61.00 332.93,-61.21 333.48,-61.79 333.93,-62.38 334.29,-63.02 334.57,-63.71 334.75,-64.42 334.86,-65.23 334.86,-65.51 334.86,-68.43 334.86,-69.03" via=":222_4_0" dir="r" state="m">
        <param key="signalID" value="395 381"/>
    </connection>
    <connection from="-10" to="16" fromLane="0" toLane="0" shape="325.16,-59.47 326.96,-59.47 328.12,-59.41 329.30,-59.24 330.46,-58.95 331.58,-58.55 332.67,-58.03 333.69,-57.42 334.63,-56.73 335.32,-56.12 336.13,-55.27 336.87,-54.31 337.50,-53.28 338.02,-52.18 338.42,-51.04 338.70,-49.85 338.84,-48.69 338.87,-47.89 338.87,-46.42" via=":222_5_0" dir="l" state="m">
        <param key="signalID" value="395 381"/>
    </connection>
    <connection from="-11" to="8" fromLane="0" toLane="0" via=":8.11_0_0" dir="s" state="M"/>
    <connection from="-12" to="-19" fromLane="0" toLane="0" shape="325.67,-199.16 328.11,-199.16 328.92,-199.20 329.69,-199.33 330.45,-199.54 331.17,-199.83 331.87,-200.20 332.55,-200.66 332.82,-200.88 333.39,-201.44 333.84,-202.02 334.20,-202.66 334.48,-203.34 334.67,-204.05 334.77,-204.85 334.78,-205.12 334.77,-207.66 334.77,-209.16" via=":194_4_0" dir="r" state="m">
        <param key="signalID" value="385 378"/>
    </connection>
    <connection from="-12" to="18" fromLane="0" toLane="0" shape="325.67,-199.16 328.12,-199.16 329.32,-199.09 330.54,-198.87 331.73,-198.50 332.86,-197.99 333.92,-197.35 334.90,-196.58 335.78,-195.71 336.56,-194.73 337.21,-193.72 337.75,-192.65 338.19,-191.53 338.51,-190.37 338.71,-189.19 338.78,-188.07 338.79,-187.79 338.79,-185.65" via=":194_5_0" dir="l" state="m">
        <param key="signalID" value="385 378"/>
    </connection>
    <connection from="-13" to="3" fromLane="0" toLane="0" via=":3.13_1_0" dir="s" state="M"/>
    <connection from="-14" to="7" fromLane="0" toLane="0" via=":7.14_0_0" dir="s" state="M"/>
    <connection from="-15" to="20" fromLane="0" toLane="0" via=":20.15_0_0" dir="s" state="M"/>
    <connection from="-16" to="10" fromLane="0" toLane="0" shape="334.87,-46.42 334.87,-48.48 334.82,-49.29 334.69,-50.05 334.48,-50.80 334.18,-51.51 333.81,-52.19 333.36,-52.82 332.84,-53.40 332.23,-53.95 331.60,-54.39 330.92,-54.77 330.20,-55.07 329.45,-55.29 328.68,-55.42 327.86,-55.47 325.62,-55.47 325.16,-55.47" via=":222_0_0" dir="r" state="M">
        <param key="signalID" value="361 383"/>
    </connection>
    <connection from="-16" to="-17" fromLane="0" toLane="0" shape="334.87,-46.42 334.87,-46.92 334.87,-48.42 334.86,-57.97 334.86,-66.42 334.86,-68.42 334.86,-69.03" via=":222_1_0" dir="s" state="M">
        <param key="signalID" value="361 383"/>
    </connection>
    <connection from="-17" to="4" fromLane="0" toLane="0" shape="334.83,-120.58 334.83,-123.06 334.77,-123.85 334.63,-124.58 334.40,-125.29 334.08,-125.97 333.68,-126.60 333.20,-127.19 332.75,-127.62 332.12,-128.11 331.44,-128.53 330.73,-128.88 329.98,-129.15 329.21,-129.35 328.42,-129.47 327.58,-129.52 325.64,-129.52" via=":278_0_0" dir="r" state="M">
        <param key="signalID" value="382 389"/>
    </connection>
    <connection from="-17" to="-18" fromLane="0" toLane="0" shape="334.83,-120.58 334.83,-121.55 334.83,-122.58 334.82,-132.61 334.82,-140.58 334.81,-142.58 334.81,-143.67" via=":278_1_0" dir="s" state="M">
        <param key="signalID" value="382 388 389"/>
    </connection>
    <connection from="-18" to="12" fromLane="0" toLane="0" shape="334.79,-185.65 334.79,-188.34 334.74,-189.14 334.61,-189.90 334.39,-190.64 334.09,-191.35 333.71,-192.02 333.25,-192.65 332.78,-193.17 332.19,-193.68 331.56,-194.12 330.88,-194.49 330.16,-194.78 329.42,-194.99 328.65,-195.12 327.88,-195.16 325.67,-195.16" via=":194_0_0" dir="r" state="M">
        <param key="signalID" value="379"/>
    </connection>
    <connection from="-18" to="-19" fromLane="0" toLane="0" shape="334.79,-185.65 334.79,-187.04 334.79,-187.65 334.78,-198.10 334.78,-205.65 334.77,-207.65 334.77,-209.16" via=":194_1_0" dir="s" state="M">
        <param key="signalID" value="380 379"/>
    </connection>
    <connection from="-19" to="6" fromLane="0" toLane="0" shape="334.71,-317.45 334.71,-319.76 334.66,-320.57 334.53,-321.34 334.32,-322.09 334.02,-322.81 333.65,-323.49 333.20,-324.15 332.79,-324.61 332.23,-325.14 331.62,-325.59 330.96,-325.97 330.26,-326.26 329.53,-326.46 328.75,-326.59 328.14,-326.61 325.73,-326.61" via=":143_0_0" dir="r" state="m">
        <param key="signalID" value="372"/>
    </connection>
    <connection from="-19" to="-7" fromLane="0" toLane="0" shape="334.71,-317.45 334.71,-319.51 334.77,-320.68 334.96,-321.88 335.27,-323.05 335.71,-324.18 336.26,-325.25 336.92,-326.27 337.70,-327.21 338.61,-328.10 339.60,-328.85 340.67,-329.48 341.80,-329.97 342.99,-330.33 344.20,-330.55 345.33,-330.61 347.73,-330.61" via=":143_1_0" dir="l" state="m">
        <param key="signalID" value="372"/>
    </connection>
    <connection from="-2" to="-3" fromLane="0" toLane="0" shape="102.69,2.05 101.38,2.05 99.38,2.05 91.72,2.05 81.38,2.04 80.75,2.04 79.38,2.04" via=":110_0_0" dir="s" state="M">
        <param key="signalID" value="369 364"/>
    </connection>
    <connection from="-2" to="-21" fromLane="0" toLane="0" shape="102.69,2.05 101.38,2.05 97.23,2.05 95.97,1.96 94.71,1.68 93.50,1.22 92.38,0.59 91.42,-0.15 90.93,-0.62 90.12,-1.56 89.43,-2.65 88.91,-3.82 88.56,-5.06 88.40,-6.26 88.37,-6.87 88.37,-10.68 88.37,-11.24" via=":110_1_0" dir="l" state="m">
        <param key="signalID" value="369 364"/>
    </connection>
    <connection from="-20" to="15" fromLane="0" toLane="0" via=":20.15_1_0" dir="s" state="M"/>
    <connection from="-21" to="-22" fromLane="0" toLane="0" shape="88.38,-46.15 88.38,-48.15 88.38,-57.15 88.38,-65.94 88.38,-66.15 88.38,-68.15" via=":171_4_0" dir="s" state="M">
        <param key="signalID" value="376 370"/>
    </connection>
    <connection from="-21" to="-9" fromLane="0" toLane="0" shape="88.38,-46.15 88.38,-49.02 88.44,-50.21 88.65,-51.42 88.99,-52.59 89.46,-53.73 90.05,-54.80 90.73,-55.75 91.24,-56.35 92.10,-57.18 93.10,-57.93 94.20,-58.55 95.37,-59.02 96.59,-59.33 97.77,-59.48 98.40,-59.50 101.39,-59.50" via=":171_5_0" dir="l" state="m">
        <param key="signalID" value="376 370"/>
    </connection>
    <connection from="-22" to="-23" fromLane="0" toLane="0" shape="88.39,-119.84 88.39,-121.38 88.39,-121.84 88.39,-130.84 88.39,-139.84 88.39,-140.82 88.39,-141.84" via=":306_4_0" dir="s" state="M">
        <param key="signalID" value="375 391"/>
    </connection>
    <connection from="-22" to="-4" fromLane="0" toLane="0" shape="88.39,-119.84 88.39,-122.13 88.45,-123.31 88.63,-124.50 88.94,-125.66 89.36,-126.79 89.90,-127.87 90.54,-128.89 91.23,-129.77 91.47,-130.04 92.28,-130.84 93.26,-131.60 94.32,-132.23 95.45,-132.74 96.63,-133.11 97.85,-133.34 99.03,-133.41 101.42,-133.41" via=":306_5_0" dir="l" state="m">
        <param key="signalID" value="375 391"/>
    </connection>
    <connection from="-23" to="-24" fromLane="0" toLane="0" shape="88.40,-186.33 88.40,-188.33 88.40,-197.33 88.40,-206.33 88.40,-206.89 88.40,-208.33" via=":255_4_0" dir="s" state="M">
        <param key="signalID" value="390 386"/>
    </connection>
    <connection from="-23" to="-12" fromLane="0" toLane="0" shape="88.40,-186.33 88.40,-189.14 88.47,-190.35 88.70,-191.58 89.08,-192.77 89.61,-193.90 90.27,-194.96 91.00,-195.86 91.37,-196.25 92.24,-197.02 93.27,-197.73 94.39,-198.31 95.56,-198.74 96.78,-199.01 97.94,-199.13 98.38,-199.14 101.42,-199.14" via=":255_5_0" dir="l" state="m">
        <param key="signalID" value="390 386"/>
    </connection>
    <connection from="-24" to="5" fromLane="0" toLane="0" shape="88.42,-317.30 88.42,-317.41 88.38,-318.31 88.28,-319.13 88.10,-319.94 87.85,-320.72 87.53,-321.49 87.15,-322.22 86.71,-322.92 86.19,-323.60 85.93,-323.89 85.33,-324.49 84.70,-324.99 84.03,-325.43 83.31,-325.81 82.57,-326.11 81.80,-326.34 81.01,-326.49 80.15,-326.57 79.79,-326.58 79.64,-326.58" via=":87_4_0" dir="r" state="m">
        <param key="signalID" value="368 384"/>
    </connection>
    <connection from="-24" to="-6" fromLane="0" toLane="0" shape="88.42,-317.30 88.42,-317.57 88.47,-318.67 88.63,-319.84 88.89,-320.99 89.26,-322.11 89.72,-323.20 90.28,-324.23 90.93,-325.22 91.64,-326.12 92.23,-326.75 93.08,-327.54 94.02,-328.26 95.01,-328.89 96.07,-329.43 97.16,-329.87 98.30,-330.20 99.46,-330.44 100.60,-330.56 101.38,-330.59 101.62,-330.59" via=":87_5_0" dir="l" state="m">
        <param key="signalID" value="368 384"/>
    </connection>
    <connection from="-25" to="9" fromLane="0" toLane="0" shape="154.02,-46.20 154.02,-49.25 153.97,-50.03 153.83,-50.78 153.60,-51.50 153.29,-52.18 152.90,-52.83 152.39,-53.48 152.24,-53.63 151.63,-54.17 151.00,-54.60 150.33,-54.95 149.63,-55.21 148.89,-55.39 148.07,-55.49 147.79,-55.49 144.99,-55.49" via=":332_0_0" dir="r" state="m">
        <param key="signalID" value="363 394"/>
    </connection>
    <connection from="-25" to="-10" fromLane="0" toLane="0" shape="154.02,-46.20 154.02,-48.97 154.09,-50.18 154.31,-51.40 154.68,-52.59 155.19,-53.72 155.83,-54.78 156.59,-55.74 157.33,-56.51 158.27,-57.28 159.28,-57.95 160.36,-58.50 161.50,-58.94 162.67,-59.25 163.86,-59.43 164.96,-59.49 167.00,-59.49 167.17,-59.49" via=":332_1_0" dir="l" state="m">
        <param key="signalID" value="363 394"/>
    </connection>
    <connection from="-3" to="13" fromLane="0" toLane="0" via=":3.13_0_0" dir="s" state="M">
        <param key="signalID" value="371"/>
    </connection>
    <connection from="-4" to="-18" fromLane="0" toLane="0" shape="325.64,-133.52 328.22,-133.52 329.02,-133.57 329.77,-133.70 330.49,-133.92 331.19,-134.23 331.84,-134.62 332.47,-135.10 332.88,-135.50 333.39,-136.09 333.82,-136.74 334.19,-137.42 334.47,-138.15 334.67,-138.90 334.79,-139.68 334.82,-140.36 334.81,-142.59 334.81,-143.67" via=":278_4_0" dir="r" state="m">
        <param key="signalID" value="387 392"/>
    </connection>
    <connection from="-4" to="17" fromLane="0" toLane="0" shape="325.64,-133.52 328.40,-133.52 329.60,-133.45 330.82,-133.22 332.01,-132.85 333.14,-132.34 334.20,-131.70 335.15,-130.96 335.84,-130.29 336.62,-129.38 337.30,-128.36 337.86,-127.28 338.30,-126.14 338.61,-124.95 338.78,-123.77 338.83,-122.82 338.83,-120.58" via=":278_5_0" dir="l" state="m">
        <param key="signalID" value="387 392"/>
    </connection>
    <connection from="-5" to="-6" fromLane="0" toLane="0" shape="79.64,-330.58 80.79,-330.58 81.41,-330.58 90.63,-330.58 99.41,-330.59 101.62,-330.59" via=":87_2_0" dir="s" state="M">
        <param key="signalID" value="366"/>
    </connection>
    <connection from="-5" to="24" fromLane="0" toLane="0" shape="79.64,-330.58 79.91,-330.58 81.02,-330.52 82.20,-330.35 83.36,-330.06 84.49,-329.66 85.57,-329.15 86.59,-328.54 87.56,-327.84 88.41,-327.08 88.87,-326.60 89.60,-325.74 90.27,-324.78 90.87,-323.77 91.37,-322.71 91.77,-321.61 92.08,-320.47 92.29,-319.32 92.40,-318.19 92.42,-317.52 92.42,-317.30" via=":87_3_0" dir="l" state="m">
        <param key="signalID" value="366"/>
    </connection>
    <connection from="-6" to="-7" fromLane="0" toLane="0" shape="325.73,-330.61 327.74,-330.61 336.73,-330.61 345.74,-330.61 347.71,-330.61" via=":143_4_0" dir="s" state="M">
        <param key="signalID" value="373 367"/>
    </connection>
    <connection from="-6" to="19" fromLane="0" toLane="0" shape="325.73,-330.61 328.72,-330.61 329.94,-330.53 331.17,-330.29 332.36,-329.90 333.49,-329.36 334.55,-328.67 335.44,-327.91 335.89,-327.46 336.64,-326.57 337.31,-325.54 337.86,-324.43 338.28,-323.27 338.56,-322.07 338.69,-320.91 338.71,-320.30 338.71,-317.45" via=":143_5_0" dir="l" state="m">
        <param key="signalID" value="373 367"/>
    </connection>
    <connection from="-7" to="14" fromLane="0" toLane="0" via=":7.14_1_0" dir="s" state="M">
        <param key="signalID" value="374"/>
    </connection>
    <connection from="-8" to="11" fromLane="0" toLane="0" via=":8.11_1_0" dir="s" state="M"/>
    <connection from="-9" to="-10" fromLane="0" toLane="0" shape="144.99,-59.49 145.20,-59.49 146.99,-59.49 156.19,-59.49 164.99,-59.49 166.99,-59.49 167.17,-59.49" via=":332_4_0" dir="s" state="M">
        <param key="signalID" value="393 377"/>
    </connection>
    <connection from="-9" to="25" fromLane="0" toLane="0" shape="144.99,-59.49 147.71,-59.49 148.90,-59.43 150.12,-59.21 151.30,-58.86 152.43,-58.38 153.50,-57.76 154.43,-57.07 154.94,-56.62 155.76,-55.76 156.50,-54.75 157.11,-53.65 157.57,-52.47 157.87,-51.25 158.00,-50.08 158.02,-49.54 158.02,-46.20" via=":332_5_0" dir="l" state="m">
        <param key="signalID" value="393 377"/>
    </connection>
    <connection from="0" to="-11" fromLane="0" toLane="0" via=":11.0_1_0" dir="s" state="M">
        <param key="signalID" value="362"/>
    </connection>
    <connection from="1" to="-16" fromLane="0" toLane="0" shape="325.63,-1.99 328.94,-1.99 329.00,-1.99 329.85,-2.06 330.58,-2.22 331.29,-2.47 331.96,-2.81 332.59,-3.22 333.23,-3.78 333.19,-3.74 333.74,-4.38 334.15,-5.00 334.47,-5.67 334.70,-6.37 334.84,-7.10 334.90,-7.87 334.89,-10.79" via=":26_4_0" dir="r" state="M">
        <param key="signalID" value="361"/>
    </connection>
    <connection from="1" to="0" fromLane="0" toLane="0" shape="325.63,-1.99 326.28,-1.99 327.63,-1.99 337.26,-1.99 345.63,-2.00 347.63,-2.00 348.23,-2.00" via=":26_5_0" dir="s" state="M">
        <param key="signalID" value="360"/>
    </connection>
    <connection from="10" to="25" fromLane="0" toLane="0" shape="167.17,-55.49 167.00,-55.49 164.86,-55.49 164.25,-55.47 163.45,-55.35 162.69,-55.16 161.96,-54.89 161.26,-54.54 160.60,-54.12 159.97,-53.61 159.65,-53.29 159.15,-52.68 158.75,-52.05 158.44,-51.37 158.21,-50.66 158.07,-49.92 158.02,-49.14 158.02,-46.20" via=":332_2_0" dir="r" state="M">
        <param key="signalID" value="381 395"/>
    </connection>
    <connection from="10" to="9" fromLane="0" toLane="0" shape="167.17,-55.49 166.99,-55.49 164.99,-55.49 156.19,-55.49 146.99,-55.49 145.20,-55.49 144.99,-55.49" via=":332_3_0" dir="s" state="M">
        <param key="signalID" value="381 395"/>
    </connection>
    <connection from="11" to="-0" fromLane="0" toLane="0" via=":11.0_0_0" dir="s" state="M"/>
    <connection from="12" to="23" fromLane="0" toLane="0" shape="101.42,-195.14 99.04,-195.14 98.71,-195.13 97.87,-195.05 97.09,-194.89 96.34,-194.65 95.61,-194.33 94.92,-193.94 94.22,-193.44 94.21,-193.43 93.63,-192.86 93.20,-192.29 92.86,-191.66 92.61,-191.00 92.46,-190.30 92.40,-189.56 92.40,-186.33" via=":255_0_0" dir="r" state="m">
        <param key="signalID" value="378 385"/>
    </connection>
    <connection from="12" to="-24" fromLane="0" toLane="0" shape="101.42,-195.14 99.67,-195.14 99.36,-195.15 98.24,-195.23 97.04,-195.44 95.88,-195.78 94.76,-196.24 93.70,-196.81 92.70,-197.49 91.84,-198.22 91.59,-198.46 90.83,-199.29 90.10,-200.29 89.50,-201.36 89.02,-202.49 88.68,-203.67 88.47,-204.88 88.40,-206.07 88.40,-208.33" via=":255_1_0" dir="l" state="m">
        <param key="signalID" value="378 384"/>
    </connection>
    <connection from="13" to="-15" fromLane="0" toLane="0" via=":15.13_0_0" dir="s" state="M"/>
    <connection from="14" to="-8" fromLane="0" toLane="0" via=":8.14_0_0" dir="s" state="M"/>
    <connection from="15" to="-13" fromLane="0" toLane="0" via=":15.13_1_0" dir="s" state="M"/>
    <connection from="16" to="0" fromLane="0" toLane="0" shape="338.89,-10.79 338.90,-7.25 338.95,-6.52 339.10,-5.84 339.35,-5.19 339.70,-4.58 340.13,-4.03 340.74,-3.47 340.64,-3.55 341.36,-3.05 342.04,-2.68 342.76,-2.38 343.51,-2.17 344.28,-2.04 345.09,-2.00 347.63,-2.00 348.23,-2.00" via=":26_2_0" dir="r" state="m">
        <param key="signalID" value="383 361"/>
    </connection>
    <connection from="16" to="-1" fromLane="0" toLane="0" shape="338.89,-10.79 338.90,-7.93 338.87,-7.22 338.70,-6.02 338.36,-4.80 337.86,-3.64 337.20,-2.55 336.41,-1.56 335.51,-0.71 334.79,-0.15 333.80,0.48 332.72,1.03 331.59,1.45 330.42,1.76 329.23,1.95 328.06,2.01 325.63,2.01" via=":26_3_0" dir="l" state="m">
        <param key="signalID" value="383 360"/>
    </connection>
    <connection from="17" to="16" fromLane="0" toLane="0" shape="338.86,-69.03 338.86,-68.42 338.86,-66.42 338.86,-57.97 338.87,-48.42 338.87,-46.92 338.87,-46.42" via=":222_2_0" dir="s" state="M">
        <param key="signalID" value="389 382"/>
    </connection>
    <connection from="17" to="10" fromLane="0" toLane="0" shape="338.86,-69.03 338.86,-68.43 338.86,-65.90 338.80,-64.89 338.60,-63.67 338.25,-62.48 337.75,-61.34 337.12,-60.27 336.35,-59.28 335.48,-58.40 334.57,-57.67 333.56,-57.01 332.48,-56.46 331.35,-56.03 330.18,-55.72 328.99,-55.53 327.81,-55.47 325.63,-55.47 325.16,-55.47" via=":222_3_0" dir="l" state="m">
        <param key="signalID" value="389 382"/>
    </connection>
    <connection from="18" to="17" fromLane="0" toLane="0" shape="338.81,-143.67 338.81,-142.58 338.82,-140.58 338.82,-132.61 338.83,-122.58 338.83,-121.55 338.83,-120.58" via=":278_2_0" dir="s" state="M">
        <param key="signalID" value="379 388"/>
    </connection>
    <connection from="18" to="4" fromLane="0" toLane="0" shape="338.81,-143.67 338.81,-142.59 338.81,-140.48 338.75,-139.32 338.54,-138.12 338.21,-136.95 337.76,-135.82 337.19,-134.75 336.50,-133.74 335.71,-132.81 334.81,-131.98 333.82,-131.25 332.75,-130.63 331.62,-130.15 330.44,-129.80 329.23,-129.58 328.03,-129.52 325.64,-129.52" via=":278_3_0" dir="l" state="m">
        <param key="signalID" value="379 388"/>
    </connection>
    <connection from="19" to="18" fromLane="0" toLane="0" shape="338.77,-209.16 338.77,-207.65 338.78,-205.65 338.78,-198.10 338.79,-187.65 338.79,-187.04 338.79,-185.65" via=":194_2_0" dir="s" state="M">
        <param key="signalID" value="372 380"/>
    </connection>
    <connection from="19" to="12" fromLane="0" toLane="0" shape="338.77,-209.16 338.77,-207.66 338.78,-204.89 338.76,-204.41 338.63,-203.24 338.32,-202.00 337.84,-200.82 337.21,-199.72 336.43,-198.71 335.57,-197.87 335.03,-197.44 334.08,-196.78 333.01,-196.21 331.88,-195.75 330.70,-195.42 329.50,-195.22 328.31,-195.16 325.67,-195.16" via=":194_3_0" dir="l" state="m">
        <param key="signalID" value="372 380"/>
    </connection>
    <connection from="2" to="-25" fromLane="0" toLane="0" shape="144.96,-1.95 148.75,-1.95 149.20,-1.97 149.98,-2.09 150.68,-2.29 151.35,-2.59 151.98,-2.97 152.57,-3.45 152.79,-3.66 153.26,-4.26 153.61,-4.87 153.86,-5.52 154.01,-6.21 154.07,-6.94 154.07,-10.71 154.07,-11.02" via=":54_4_0" dir="r" state="M">
        <param key="signalID" value="363"/>
    </connection>
    <connection from="2" to="1" fromLane="0" toLane="0" shape="144.96,-1.95 146.14,-1.95 146.96,-1.95 157.11,-1.96 164.96,-1.96 166.96,-1.96 168.08,-1.96" via=":54_5_0" dir="s" state="M">
        <param key="signalID" value="365 364"/>
    </connection>
    <connection from="20" to="-5" fromLane="0" toLane="0" via=":5.20_1_0" dir="s" state="M"/>
    <connection from="21" to="2" fromLane="0" toLane="0" shape="92.37,-11.24 92.37,-8.34 92.38,-7.97 92.48,-7.16 92.67,-6.42 92.93,-5.70 93.29,-5.03 93.71,-4.39 94.25,-3.78 94.46,-3.58 95.09,-3.07 95.74,-2.68 96.43,-2.37 97.15,-2.14 97.89,-2.00 98.68,-1.95 101.38,-1.95 102.69,-1.95" via=":110_2_0" dir="r" state="m">
        <param key="signalID" value="370 376"/>
    </connection>
    <connection from="21" to="-3" fromLane="0" toLane="0" shape="92.37,-11.24 92.37,-10.68 92.37,-7.39 92.31,-6.32 92.08,-5.08 91.68,-3.88 91.12,-2.74 90.42,-1.68 89.59,-0.74 88.74,0.02 87.70,0.73 86.57,1.30 85.37,1.71 84.13,1.96 82.90,2.04 79.38,2.04" via=":110_3_0" dir="l" state="m">
        <param key="signalID" value="371 376"/>
    </connection>
    <connection from="22" to="-9" fromLane="0" toLane="0" shape="92.38,-68.15 92.38,-64.43 92.39,-64.02 92.52,-63.28 92.74,-62.62 93.06,-62.01 93.47,-61.46 93.98,-60.95 94.37,-60.64 95.04,-60.23 95.73,-59.92 96.44,-59.69 97.18,-59.55 97.96,-59.50 101.39,-59.50" via=":171_2_0" dir="r" state="M">
        <param key="signalID" value="377 391"/>
    </connection>
    <connection from="22" to="21" fromLane="0" toLane="0" shape="92.38,-68.15 92.38,-66.15 92.38,-65.94 92.38,-57.15 92.38,-48.15 92.38,-46.15" via=":171_3_0" dir="s" state="M">
        <param key="signalID" value="375 391"/>
    </connection>
    <connection from="23" to="-4" fromLane="0" toLane="0" shape="92.39,-141.84 92.39,-139.00 92.45,-138.21 92.60,-137.50 92.85,-136.82 93.19,-136.18 93.62,-135.59 94.20,-134.98 94.11,-135.06 94.79,-134.53 95.43,-134.14 96.12,-133.82 96.84,-133.60 97.59,-133.46 98.37,-133.41 101.42,-133.41" via=":306_2_0" dir="r" state="M">
        <param key="signalID" value="386 392"/>
    </connection>
    <connection from="23" to="22" fromLane="0" toLane="0" shape="92.39,-141.84 92.39,-140.82 92.39,-139.84 92.39,-130.84 92.39,-121.84 92.39,-121.38 92.39,-119.84" via=":306_3_0" dir="s" state="M">
        <param key="signalID" value="386 390"/>
    </connection>
    <connection from="24" to="-12" fromLane="0" toLane="0" shape="92.40,-208.33 92.40,-205.73 92.42,-205.21 92.53,-204.41 92.72,-203.67 93.00,-202.95 93.35,-202.27 93.79,-201.64 94.31,-201.02 94.61,-200.74 95.25,-200.25 95.90,-199.86 96.59,-199.55 97.32,-199.33 98.06,-199.19 98.85,-199.14 101.42,-199.14" via=":255_2_0" dir="r" state="M">
        <param key="signalID" value="368 385"/>
    </connection>
    <connection from="24" to="23" fromLane="0" toLane="0" shape="92.40,-208.33 92.40,-206.89 92.40,-206.33 92.40,-197.33 92.40,-188.33 92.40,-186.33" via=":255_3_0" dir="s" state="M">
        <param key="signalID" value="368 384"/>
    </connection>
    <connection from="25" to="1" fromLane="0" toLane="0" shape="158.07,-11.02 158.07,-7.53 158.10,-6.94 158.22,-6.17 158.44,-5.45 158.74,-4.77 159.12,-4.13 159.59,-3.53 159.88,-3.23 160.47,-2.77 161.08,-2.42 161.74,-2.17 162.43,-2.01 163.16,-1.96 166.96,-1.96 168.08,-1.96" via=":54_2_0" dir="r" state="m">
        <param key="signalID" value="394 363"/>
    </connection>
    <connection from="25" to="-2" fromLane="0" toLane="0" shape="158.07,-11.02 158.07,-10.72 158.07,-7.33 157.98,-6.12 157.71,-4.87 157.27,-3.67 156.66,-2.54 155.90,-1.51 155.09,-0.68 154.79,-0.42 153.89,0.27 152.83,0.90 151.69,1.40 150.51,1.76 149.29,1.98 148.09,2.04 144.96,2.05" via=":54_3_0" dir="l" state="m">
        <param key="signalID" value="394 364"/>
    </connection>
    <connection from="3" to="-21" fromLane="0" toLane="0" shape="79.38,-1.96 82.47,-1.96 83.26,-2.00 84.01,-2.13 84.74,-2.35 85.44,-2.66 86.10,-3.04 86.70,-3.50 87.12,-3.91 87.56,-4.47 87.91,-5.08 88.16,-5.74 88.31,-6.43 88.37,-7.16 88.37,-10.67 88.37,-11.24" via=":110_4_0" dir="r" state="M">
        <param key="signalID" value="370"/>
    </connection>
    <connection from="3" to="2" fromLane="0" toLane="0" shape="79.38,-1.96 80.75,-1.96 81.38,-1.96 91.72,-1.95 99.38,-1.95 101.38,-1.95 102.69,-1.95" via=":110_5_0" dir="s" state="M">
        <param key="signalID" value="369 371"/>
    </connection>
    <connection from="4" to="22" fromLane="0" toLane="0" shape="101.42,-129.41 98.55,-129.41 98.10,-129.40 97.32,-129.28 96.61,-129.08 95.94,-128.79 95.30,-128.41 94.72,-127.95 94.19,-127.41 93.84,-126.97 93.40,-126.29 93.04,-125.58 92.76,-124.85 92.56,-124.08 92.43,-123.30 92.39,-122.48 92.39,-119.84" via=":306_0_0" dir="r" state="m">
        <param key="signalID" value="392 387"/>
    </connection>
    <connection from="4" to="-23" fromLane="0" toLane="0" shape="101.42,-129.41 97.98,-129.41 96.88,-129.48 95.65,-129.70 94.46,-130.08 93.32,-130.61 92.26,-131.28 91.29,-132.07 90.52,-132.89 89.78,-133.92 89.18,-135.05 88.74,-136.25 88.48,-137.50 88.39,-138.74 88.39,-141.84" via=":306_1_0" dir="l" state="m">
        <param key="signalID" value="390 387"/>
    </connection>
    <connection from="5" to="-20" fromLane="0" toLane="0" via=":5.20_0_0" dir="s" state="M">
        <param key="signalID" value="366"/>
    </connection>
    <connection from="6" to="24" fromLane="0" toLane="0" shape="101.62,-326.59 101.47,-326.59 100.91,-326.57 100.07,-326.48 99.27,-326.32 98.48,-326.09 97.72,-325.79 97.00,-325.41 96.31,-324.98 95.66,-324.48 95.04,-323.90 94.69,-323.53 94.16,-322.87 93.71,-322.18 93.32,-321.46 93.00,-320.71 92.75,-319.93 92.57,-319.13 92.46,-318.31 92.42,-317.42 92.42,-317.30" via=":87_0_0" dir="r" state="M">
        <param key="signalID" value="367 373"/>
    </connection>
    <connection from="6" to="5" fromLane="0" toLane="0" shape="101.62,-326.59 99.41,-326.59 90.63,-326.58 81.41,-326.58 80.79,-326.58 79.64,-326.58" via=":87_1_0" dir="s" state="M">
        <param key="signalID" value="373 367"/>
    </connection>
    <connection from="7" to="19" fromLane="0" toLane="0" shape="347.73,-326.61 345.67,-326.61 345.65,-326.61 344.78,-326.55 344.03,-326.40 343.29,-326.17 342.59,-325.86 341.93,-325.47 341.31,-325.00 340.69,-324.41 340.69,-324.41 340.14,-323.73 339.71,-323.06 339.36,-322.35 339.08,-321.61 338.87,-320.85 338.75,-320.07 338.71,-319.24 338.71,-317.45" via=":143_2_0" dir="r" state="M">
        <param key="signalID" value="374"/>
    </connection>
    <connection from="7" to="6" fromLane="0" toLane="0" shape="347.71,-326.61 345.74,-326.61 336.73,-326.61 327.74,-326.61 325.73,-326.61" via=":143_3_0" dir="s" state="M">
        <param key="signalID" value="374"/>
    </connection>
    <connection from="8" to="-14" fromLane="0" toLane="0" via=":8.14_1_0" dir="s" state="M"/>
    <connection from="9" to="21" fromLane="0" toLane="0" shape="101.39,-55.50 99.55,-55.50 98.79,-55.47 97.99,-55.35 97.22,-55.15 96.47,-54.88 95.75,-54.54 95.07,-54.13 94.42,-53.64 94.04,-53.29 93.54,-52.70 93.13,-52.08 92.81,-51.41 92.57,-50.71 92.43,-49.98 92.38,-49.21 92.38,-46.15" via=":171_0_0" dir="r" state="m">
        <param key="signalID" value="377 393"/>
    </connection>
    <connection from="9" to="-22" fromLane="0" toLane="0" shape="101.39,-55.50 98.86,-55.50 98.13,-55.52 96.96,-55.67 95.77,-55.95 94.62,-56.37 93.52,-56.92 92.49,-57.59 91.59,-58.33 91.06,-58.85 90.30,-59.76 89.62,-60.81 89.08,-61.94 88.69,-63.14 88.46,-64.37 88.38,-65.58 88.38,-68.15" via=":171_1_0" dir="l" state="m">
        <param key="signalID" value="375 393"/>
    </connection>

    <connection from=":11.0_0" to="-0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11.0_1" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_1" to="-21" fromLane="0" toLane="0" via=":110_6_0" dir="l" state="m"/>
    <connection from=":110_6" to="-21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_2" to="2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_3" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_4" to="-21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_5" to="2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_0" to="6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":143_1" to="-7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":143_2" to="19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":143_3" to="6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_4" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_5" to="19" fromLane="0" toLane="0" via=":143_6_0" dir="l" state="m"/>
    <connection from=":143_6" to="19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15.13_0" to="-15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15.13_1" to="-13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":171_0" to="21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":171_1" to="-22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":171_2" to="-9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":171_3" to="21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":171_4" to="-22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":171_5" to="-9" fromLane="0" toLane="0" via=":171_6_0" dir="l" state="m"/>
    <connection from=":171_6" to="-9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":194_0" to="12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":194_1" to="-19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":194_2" to="18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":194_3" to="12" fromLane="0" toLane="0" via=":194_6_0" dir="l" state="m"/>
    <connection from=":194_6" to="12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":194_4" to="-19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":194_5" to="18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20.15_0" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20.15_1" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_0" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":222_1" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_2" to="16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_3" to="10" fromLane="0" toLane="0" via=":222_6_0" dir="l" state="m"/>
    <connection from=":222_6" to="10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":222_4" to="-17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":222_5" to="16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":255_0" to="23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":255_1" to="-24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":255_2" to="-12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":255_3" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_4" to="-24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":255_5" to="-12" fromLane="0" toLane="0" via=":255_6_0" dir="l" state="m"/>
    <connection from=":255_6" to="-12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_0" to="-1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_1" to="-16" fromLane="0" toLane="0" via=":26_6_0" dir="l" state="m"/>
    <connection from=":26_6" to="-16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_2" to="0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_3" to="-1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_4" to="-16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_5" to="0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_0" to="4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":278_1" to="-18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_2" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278_3" to="4" fromLane="0" toLane="0" via=":278_6_0" dir="l" state="m"/>
    <connection from=":278_6" to="4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":278_4" to="-18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":278_5" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3.13_0" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3.13_1" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_0" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":306_1" to="-23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":306_2" to="-4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":306_3" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_4" to="-23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":306_5" to="-4" fromLane="0" toLane="0" via=":306_6_0" dir="l" state="m"/>
    <connection from=":306_6" to="-4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":332_0" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":332_1" to="-10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":332_2" to="25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":332_3" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":332_4" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":332_5" to="25" fromLane="0" toLane="0" via=":332_6_0" dir="l" state="m"/>
    <connection from=":332_6" to="25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5.20_0" to="-20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5.20_1" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_0" to="-2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_1" to="-25" fromLane="0" toLane="0" via=":54_6_0" dir="l" state="m"/>
    <connection from=":54_6" to="-25" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_2" to="1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_3" to="-2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_4" to="-25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":54_5" to="1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7.14_0" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7.14_1" to="14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.11_0" to="8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.11_1" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.14_0" to="-8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.14_1" to="-14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_0" to="24" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_1" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_2" to="-6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_3" to="24" fromLane="0" toLane="0" via=":87_6_0" dir="l" state="m"/>
    <connection from=":87_6" to="24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":87_4" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_5" to="-6" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
