<?xml version="1.0" encoding="UTF-8"?>
<!--
  multihost-unicast.xml - Cyclone DDS 0.10 configuration for several hosts on
  a network WITHOUT multicast (routed networks, clouds, some Wi-Fi).

      export LCAC_IFACE=eth0
      export CYCLONEDDS_URI='file:///opt/lcac/deploy/cyclonedds/multihost-unicast.xml,<Discovery><Peers><Peer address="10.0.0.1"/><Peer address="10.0.0.2"/></Peers></Discovery>'

  The peers (every host of the exercise, this one included; addresses or
  names) are not in this file: they belong to the exercise, not to the
  configuration.  Give them as above (Cyclone reads the comma-separated
  sources in order and adds the Peer lists together), or as "peers:" in a
  federation manifest, which lcac-deploy and lcac-deploy with its systemd-env option
  append the same way.

  Without multicast a participant finds the others by sending its
  announcement to each peer at the unicast port of every participant index
  0..MaxAutoParticipantIndex, so each participant takes an index of its own
  (ParticipantIndex auto) and the range must cover the participants of the
  busiest host: eight federates at most per host, plus tools; 0..19.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${LCAC_IFACE:?set LCAC_IFACE to the federation network's interface}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>19</MaxAutoParticipantIndex>
      <SPDPInterval>5 s</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
