<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profile the launcher gives its node processes (and itself) unless
  FASTRTPS_DEFAULT_PROFILES_FILE or FASTDDS_DEFAULT_PROFILES_FILE is already set
  (rover_bringup.dds). Ours: Fast DDS's default is 5 initial announcements 100 ms apart, then
  one every 3 s, so a node process that starts after another's first 0.5 s is often found only
  at that 3 s announcement. 60 announcements 50 ms apart cover the 2-3 s the node processes
  take to start. Ours, too: reliable writers send a heartbeat every 100 ms (Fast DDS's default
  is 3 s), so that a sample a paused or starved reader missed is repaired within a control
  period, not up to 3 s later (a node SIGSTOPped for 2 s in real time then kept its step
  waiting 4 s, near the launcher's 5 s stall timeout). Nothing else changes (lease,
  transports, QoS).
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="rover_fast_discovery" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <initialAnnouncements>
            <count>60</count>
            <period>
              <sec>0</sec>
              <nanosec>50000000</nanosec>
            </period>
          </initialAnnouncements>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
  <data_writer profile_name="rover_writer" is_default_profile="true">
    <times>
      <heartbeatPeriod>
        <sec>0</sec>
        <nanosec>100000000</nanosec>
      </heartbeatPeriod>
    </times>
  </data_writer>
</profiles>
