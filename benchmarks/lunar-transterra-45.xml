<!-- redplan benchmark: the paper mission (missions/paper/lunar-transterra.xml) with a larger fleet,
     15 mobile agents (5 SherpaTT, 4 CREX, 6 CoyoteIII) and 30 immobile ones (24 Payload, 6 BaseCamp)
     instead of 8 and 21; the requirements other than the start requirement are unchanged
     (issue 11: first plan target < 0.1 s). -->
<mission>
<name>TransTerrA</name>
<description>    
    All resources are available at the starting position: lander.
    Payloads are required at two locations: b1, b2, were two mobile systems
    are expected as well.

</description>
<organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
<resources>
    <resource>
        <model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model>
        <maxCardinality>5</maxCardinality>
    </resource>
    <resource>
        <model>http://www.rock-robotics.org/2014/01/om-schema#CREX</model>
        <maxCardinality>4</maxCardinality>
    </resource>
    <resource>
        <model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model>
        <maxCardinality>6</maxCardinality>
    </resource>
    <resource>
        <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
        <maxCardinality>24</maxCardinality>
    </resource>
    <resource>
        <model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model>
        <maxCardinality>6</maxCardinality>
    </resource>
</resources>
<constants>
    <location>
        <id>lander</id>
        <radius>moon</radius>
        <latitude>-83.82009</latitude>
        <longitude>87.53932</longitude>
    </location>
    <location>
        <id>base1</id>
        <radius>moon</radius>
        <latitude>-84.1812</latitude>
        <longitude>87.60494</longitude>
    </location>
    <location>
        <id>base2</id>
        <radius>moon</radius>
        <latitude>-83.58491</latitude>
        <longitude>85.98319</longitude>
    </location>
    <location>
        <id>b1</id>
        <radius>moon</radius>
        <latitude>-84.1812</latitude>
        <longitude>87.60494</longitude>
    </location>
    <location>
        <id>b2</id>
        <radius>moon</radius>
        <latitude>-83.96893</latitude>
        <longitude>86.75471</longitude>
    </location>
    <location>
        <id>b3</id>
        <radius>moon</radius>
        <latitude>-83.66856</latitude>
        <longitude>87.42557</longitude>
    </location>
    <location>
        <id>b4</id>
        <radius>moon</radius>
        <latitude>-83.54570</latitude>
        <longitude>87.09851</longitude>
    </location>
    <location>
        <id>b5</id>
        <radius>moon</radius>
        <latitude>-83.82009</latitude>
        <longitude>84.66000</longitude>
    </location>
    <location>
        <id>b6</id>
        <radius>moon</radius>
        <latitude>-83.77371</latitude>
        <longitude>84.70960</longitude>
    </location>
    <location>
        <id>b7</id>
        <radius>moon</radius>
        <latitude>-83.34083</latitude>
        <longitude>84.64467</longitude>
    </location>
</constants>
<requirements>
    <requirement id="0">
        <spatial-requirement>
            <location>
                <id>lander</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t0</from>
            <to>t1</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model>
                <minCardinality>5</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#CREX</model>
                <minCardinality>4</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model>
                <minCardinality>6</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>24</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model>
                <minCardinality>6</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="1">
        <spatial-requirement>
            <location>
                <id>lander</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t5</from>
            <to>t10</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="2">
        <spatial-requirement>
            <location>
                <id>b1</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t2</from>
            <to>t3</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#EmiPowerProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="3">
        <spatial-requirement>
            <location>
                <id>b1</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t3</from>
            <to>t14</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>1</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="4">
        <spatial-requirement>
            <location>
                <id>b2</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t2</from>
            <to>t3</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#LogisticHubProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#EmiPowerProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="5">
        <spatial-requirement>
            <location>
                <id>b1</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t4</from>
            <to>t7</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model>
                <minCardinality>1</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="6">
        <spatial-requirement>
            <location>
                <id>b4</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t6</from>
            <to>t7</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model>
                <minCardinality>1</minCardinality>
            </resource>
              <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="7">
        <spatial-requirement>
            <location>
                <id>b4</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t8</from>
            <to>t9</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="8">
        <spatial-requirement>
            <location>
                <id>b6</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t10</from>
            <to>t14</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>1</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
    <requirement id="9">
        <spatial-requirement>
            <location>
                <id>b7</id>
            </location>
        </spatial-requirement>
        <temporal-requirement>
            <from>t12</from>
            <to>t14</to>
        </temporal-requirement>
        <resource-requirement>
            <resource>
                <model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model>
                <minCardinality>3</minCardinality>
            </resource>
        </resource-requirement>
    </requirement>
</requirements>
<constraints>
    <temporal-constraints>
        <greaterThan lval="t2" rval="t1" />
        <greaterThan lval="t3" rval="t2" />
        <greaterThan lval="t4" rval="t3" />
        <greaterThan lval="t5" rval="t4" />
        <greaterThan lval="t6" rval="t5" />
        <greaterThan lval="t7" rval="t6" />
        <greaterThan lval="t8" rval="t7" />
        <greaterThan lval="t9" rval="t8" />
        <greaterThan lval="t10" rval="t9" />
        <greaterThan lval="t11" rval="t10" />
        <greaterThan lval="t12" rval="t11" />
        <greaterThan lval="t13" rval="t12" />
        <greaterThan lval="t14" rval="t13" />
    </temporal-constraints>
</constraints>
</mission>


