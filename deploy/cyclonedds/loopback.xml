<?xml version="1.0" encoding="UTF-8"?>
<!--
  loopback.xml - Cyclone DDS 0.10 configuration for a federation on ONE host.

      export CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds/loopback.xml

  Only the loopback interface: nothing leaves the machine, and nothing from
  the network (another exercise, another team's DDS) reaches the federates.
  Loopback cannot multicast, so Cyclone discovers the other participants of
  the host by unicast to a range of participant indices; the range is
  widened from the default 10 (0..9) to 0..31 because a federation is nine
  participants (eight federates and lcac-federation's progress reader) and
  a test or a tool on the side must still find an index.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
