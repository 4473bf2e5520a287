<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan failure-simulation mission (docs/simulation.md): three rovers, an early short image task, a stereo task by two rovers, a long survey by one rover: predicted reliabilities from about 0.2 to 0.99 -->
<mission>
  <name>sim-spread</name>
  <description>three rovers, an early short image task, a stereo task by two rovers, a long survey by one rover: predicted reliabilities from about 0.2 to 0.99</description>
  <organization_model>sim-rovers.toml</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><maxCardinality>3</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>siteA</id><x>1000</x><y>0</y><z>0</z></location>
    <location><id>siteB</id><x>1000</x><y>1000</y><z>0</z></location>
    <location><id>siteC</id><x>0</x><y>2000</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>siteA</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#ImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="2">
      <spatial-requirement><location><id>siteB</id></location></spatial-requirement>
      <temporal-requirement><from>t4</from><to>t5</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#StereoImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="3">
      <spatial-requirement><location><id>siteC</id></location></spatial-requirement>
      <temporal-requirement><from>t6</from><to>t7</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><minCardinality>0</minCardinality><maxCardinality>1</maxCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <lessThan lval="t3" rval="t4"/>
      <lessThan lval="t5" rval="t6"/>
      <duration min="600" max="600"><from>t2</from><to>t3</to></duration>
      <duration min="10000" max="10000"><from>t4</from><to>t5</to></duration>
      <duration min="25000" max="25000"><from>t6</from><to>t7</to></duration>
    </temporal-constraints>
    <model-constraints>
      <!-- the stereo task is done by two rovers: 4 cameras for r = 2 (n/r = 2), 2 power sources -->
      <min value="2"><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><requirements>2</requirements></min>
    </model-constraints>
  </constraints>
</mission>
