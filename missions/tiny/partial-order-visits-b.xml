<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: one SherpaTT at A visits B (10 km) over [t2,t3] and C (1 km) over [t4,t5]; the two visits are unordered (t1 < t2, t1 < t4), so the best order (C first) is found only when every timepoint order is searched. Same mission as partial-order-visits-a.xml with the ids of the two visits swapped -->
<mission>
  <name>partial-order-visits</name>
  <description>one SherpaTT visits B over [t2,t3] and C over [t4,t5], in either order (requirement ids B=2, C=1)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>A</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>B</id><x>10000</x><y>0</y><z>0</z></location>
    <location><id>C</id><x>1000</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>A</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>C</id></location></spatial-requirement>
      <temporal-requirement><from>t4</from><to>t5</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="2">
      <spatial-requirement><location><id>B</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t0" rval="t1"/>
      <lessThan lval="t1" rval="t2"/>
      <lessThan lval="t2" rval="t3"/>
      <lessThan lval="t1" rval="t4"/>
      <lessThan lval="t4" rval="t5"/>
    </temporal-constraints>
  </constraints>
</mission>
