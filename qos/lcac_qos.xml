<?xml version="1.0" encoding="UTF-8"?>
<!--
  lcac_qos.xml - the QoS profiles of the LCAC overland federation.

  The one place QoS is set: every federate creates its topics, readers and
  writers with one of these profiles by name ("lcac::state_30hz"), none
  sets a policy in its own code.  The syntax is the OMG "DDS Consolidated
  XML Syntax" (DDS-XML 1.0) QoS building block: qos_library / qos_profile /
  topic_qos, datareader_qos, datawriter_qos, policy and field names as in
  the DDS specification, enumerations spelled as the DCPS IDL constants
  (RELIABLE_RELIABILITY_QOS ...), durations as <sec>/<nanosec> with the
  constants DURATION_INFINITY / DURATION_INFINITE_SEC / DURATION_INFINITE_NSEC,
  counts with LENGTH_UNLIMITED.  So another vendor's DDS (RTI Connext's QoS
  profiles, OpenDDS's QoS XML loader, Cyclone DDS 11's QoS provider) can load
  this file, and its entities match ours.

  Cyclone DDS 0.10 cannot read it: federates/runtime/qos.c does (libxml2),
  and builds a dds_qos_t per profile and entity kind.

  Inheritance: base_name="library::profile" (or a profile of the same
  library) starts a profile from its base's policies, field by field; the
  profile's own elements then override what they name.

  Not in these profiles, on purpose:
   - partition: the federate runtime puts every publisher and subscriber in
     the partition named after the exercise (the federation execution),
     so several exercises share a domain without crosstalk;
   - participant, publisher and subscriber QoS: DDS defaults.

  Every profile gives the same policies to the reader, the writer and the
  topic, so that whichever of them a vendor takes as its template, requested
  and offered QoS are compatible.

  Which topic uses which profile (the topic table is in idl/README.md):

    profile                 topics
    state_30hz              TerrainMedia, FanFlow, PropulsionForces, PilotControls
    points_50hz             TerrainPoints
    forces_owned_*          CraftState (motion), OverlandForces, BagPressure (overland);
                            _takeover: a hot standby's writers once it took over
    static_data             WeightBalance, InitialConditions
    control                 FederationControl, CollisionEvent
    status                  FederateStatus
    entity_view             EntityState (lcac-entity; for any DDS tool)

  Deadlines are two to three periods, so one late frame is not a miss but a
  stalled federate is; each federate counts the missed deadlines its readers
  and writers report (requested / offered deadline missed) and prints them.
  In lockstep mode a frame may take longer than its period on purpose
  (a slow host, a frozen federation), so there the counts are information,
  not failures.
-->
<dds xmlns="http://www.omg.org/spec/DDS-XML"
     xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:schemaLocation="http://www.omg.org/spec/DDS-XML https://www.omg.org/spec/DDS-XML/20180501/dds-xml_dds_system_definitions.xsd">
  <qos_library name="lcac">

    <!--
      state_30hz: periodic state at 30 Hz (one sample per craft per frame).
      Topics: TerrainMedia, FanFlow, PropulsionForces, PilotControls, and the
      base of forces_owned (CraftState, OverlandForces, BagPressure).
       - reliable: lockstep needs every frame's input;
       - writers keep_last 64 (over two seconds of frames per craft, for
         repairs and late joiners); readers keep_all: no step waits for a
         passive reader such as the recorder, so what it holds must not be
         overwritten (every reader takes all it holds at each poll); a
         reader more than 64 samples behind the writer loses the oldest,
         so in lockstep the scenario holds a frame while a recorder is
         more than 180 ticks behind (federates/scenario/scenario.c;
         the 50 Hz writers' 64 samples are 192 ticks);
       - transient local, the writer keeping its last 64 frames per craft: a
         reader that matches late (a federate that starts after its source,
         or whose discovery is slower) still gets every frame from tick 0,
         so no start order or discovery race can lose a lockstep input;
       - deadline 0.1 s = 3 periods of 1/30 s;
       - liveliness automatic, lease 1 s: a dead writer is noticed within 1 s;
       - destination order by reception: every sample of a craft is kept
         and handed to the reader's range checks (ordering by source
         timestamp let a newer sample from another writer - a rogue -
         make the reader drop a federate's older, valid ones before any
         check saw them, and a lockstep run then waited for ever); the
         tick in every sample orders the data, not the DDS timestamp.
    -->
    <qos_profile name="state_30hz">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>64</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>64</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>64</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>64</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datawriter_qos>
    </qos_profile>

    <!--
      points_50hz: the visual's terrain heights at 50 Hz.  Topic: TerrainPoints.
      As state_30hz but the deadline is 0.06 s = 3 periods of 1/50 s.
    -->
    <qos_profile name="points_50hz">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>64</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>64</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <deadline><period><sec>0</sec><nanosec>60000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <deadline><period><sec>0</sec><nanosec>60000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>64</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>64</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <deadline><period><sec>0</sec><nanosec>60000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datawriter_qos>
    </qos_profile>

    <!--
      forces_owned: the outputs a hot standby federate takes over -
      CraftState (motion), OverlandForces and BagPressure (overland).
      state_30hz plus EXCLUSIVE ownership: a reader takes each craft's samples
      from the strongest live writer only; when it misses its deadline or
      loses liveliness, the next strongest takes over at once.  Ownership is
      requested/offered: every reader of these topics must use this profile
      (the reader part of forces_owned_primary and _standby is the same), or
      it matches no writer at all.

      The writer's strength belongs to the federate instance, not to the
      topic: each overland or motion instance creates its writers with
      forces_owned_primary (strength 20) or forces_owned_standby (strength 10),
      as it was started; a site with more standbys adds a profile with
      base_name="lcac::forces_owned" and its own strength.  Readers and topics
      may name any of the three (their parts are the same).  Strength 0 here
      is the "not configured" value.

      Ownership moves to the standby when the primary misses the deadline or
      loses liveliness, and back when the primary writes again; in lockstep
      both compute the same frame, so a reader may see a tick twice (once
      from each) and keeps one.  By-source-timestamp ordering compares the
      two hosts' clocks: keep them synchronised (NTP/PTP) well within a frame.
    -->
    <qos_profile name="forces_owned" base_name="lcac::state_30hz">
      <topic_qos>
        <ownership><kind>EXCLUSIVE_OWNERSHIP_QOS</kind></ownership>
      </topic_qos>
      <datareader_qos>
        <ownership><kind>EXCLUSIVE_OWNERSHIP_QOS</kind></ownership>
      </datareader_qos>
      <datawriter_qos>
        <ownership><kind>EXCLUSIVE_OWNERSHIP_QOS</kind></ownership>
        <ownership_strength><value>0</value></ownership_strength>
      </datawriter_qos>
    </qos_profile>

    <!-- forces_owned_primary: the primary overland / motion federate's writers. -->
    <qos_profile name="forces_owned_primary" base_name="lcac::forces_owned">
      <datawriter_qos>
        <ownership_strength><value>20</value></ownership_strength>
      </datawriter_qos>
    </qos_profile>

    <!-- forces_owned_standby: the hot standby's writers (weaker than the primary). -->
    <qos_profile name="forces_owned_standby" base_name="lcac::forces_owned">
      <datawriter_qos>
        <ownership_strength><value>10</value></ownership_strength>
      </datawriter_qos>
    </qos_profile>

    <!--
      forces_owned_takeover: a hot standby's second writer of each owned
      topic (federates/runtime/fed_standby.h), stronger than the primary.
      Created and matched when the standby starts, silent until it takes
      over: its first sample outranks the primary's at once (raising the
      first writer's strength with dds_set_qos goes through discovery, and a
      sample written right after it could still be dropped).  Autodispose
      off: a standby that stops writing disposes nothing.
    -->
    <qos_profile name="forces_owned_takeover" base_name="lcac::forces_owned">
      <datawriter_qos>
        <ownership_strength><value>30</value></ownership_strength>
        <writer_data_lifecycle>
          <autodispose_unregistered_instances>false</autodispose_unregistered_instances>
        </writer_data_lifecycle>
      </datawriter_qos>
    </qos_profile>

    <!--
      static_data: values that change rarely and that a late joiner must get
      at once.  Topics: WeightBalance, InitialConditions.
       - reliable, transient_local: the writer keeps the last sample of each
         craft and hands it to every reader that joins later (the
         late-joiner test);
       - keep_last 1 and durability_service history keep_last 1: the last
         value per craft is the value (Cyclone keeps for late joiners what
         the durability service history says);
       - no deadline (not periodic); liveliness automatic, lease 1 s.
    -->
    <qos_profile name="static_data">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
      </datawriter_qos>
    </qos_profile>

    <!--
      control: events - the instructor's federation control (start, freeze,
      run, reset, save, restore, stop) and collision events.
      Topics: FederationControl, CollisionEvent.
       - reliable, keep_all: no command and no event is ever dropped;
       - transient_local with a keep_all durability service: a federate that
         joins late gets every command already given, in order, and knows
         the federation's state;
       - no deadline (on event); liveliness automatic, lease 1 s;
       - max_blocking_time 1 s: a keep_all writer may wait that long for a
         slow reader before the write fails (and is reported).
    -->
    <qos_profile name="control">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_ALL_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_ALL_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
        </liveliness>
        <destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind></destination_order>
      </datawriter_qos>
    </qos_profile>

    <!--
      status: each federate's status (HLA join / resign), keyed by federate
      instance name, on change plus a heartbeat.  Topic: FederateStatus.
       - reliable, transient_local, keep_last 1: a federate that joins sees
         every other federate's latest status at once;
       - liveliness automatic with a short lease, 0.5 s: a federate that dies
         without resigning is reported lost within half a second (Cyclone
         asserts automatic liveliness from its own threads, so a federate
         blocked in lockstep waiting for an input is not reported lost);
       - no deadline: the heartbeat is the runtime's, not a DDS contract.
    -->
    <qos_profile name="status">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration>
        </liveliness>
      </datawriter_qos>
    </qos_profile>

    <!--
      entity_view: the craft as entities for any DDS reader - a generic
      tool, another vendor's program - that takes its vendor's default QoS
      and asks only for reliability and transient-local durability (Fast
      DDS, Cyclone, Connext: shared ownership, no deadline, automatic
      liveliness with an infinite lease, keep last 1, by reception).
      Topic: EntityState.  Every policy a reader can request is here at
      the value such a reader requests or at one it accepts:
       - shared ownership: an exclusive writer matches no default reader
         (INCOMPATIBLE_QOS on both ends), which is what shuts such readers
         out of CraftState, OverlandForces and BagPressure;
       - reliable, transient local, the writer keeping the last sample of
         each craft (history and durability service keep_last 1): a reader
         that joins late gets every craft's latest state at once, then
         every frame; an entity view is a last value, not a log, so a slow
         reader skips frames rather than holds the writer;
       - no deadline, automatic liveliness with an infinite lease: the view
         promises nothing periodic (the frames stop while the federation
         is frozen), and these are the defaults a reader requests; only a
         reader that asks for a deadline or a finite lease is refused;
       - our own reader (the recorder) keeps all it receives.
    -->
    <qos_profile name="entity_view">
      <topic_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>DURATION_INFINITE_SEC</sec><nanosec>DURATION_INFINITE_NSEC</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED_OWNERSHIP_QOS</kind></ownership>
      </topic_qos>
      <datareader_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_ALL_HISTORY_QOS</kind></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>DURATION_INFINITE_SEC</sec><nanosec>DURATION_INFINITE_NSEC</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED_OWNERSHIP_QOS</kind></ownership>
      </datareader_qos>
      <datawriter_qos>
        <reliability>
          <kind>RELIABLE_RELIABILITY_QOS</kind>
          <max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>1</depth></history>
        <durability><kind>TRANSIENT_LOCAL_DURABILITY_QOS</kind></durability>
        <durability_service>
          <service_cleanup_delay><sec>0</sec><nanosec>0</nanosec></service_cleanup_delay>
          <history_kind>KEEP_LAST_HISTORY_QOS</history_kind>
          <history_depth>1</history_depth>
          <max_samples>LENGTH_UNLIMITED</max_samples>
          <max_instances>LENGTH_UNLIMITED</max_instances>
          <max_samples_per_instance>LENGTH_UNLIMITED</max_samples_per_instance>
        </durability_service>
        <liveliness>
          <kind>AUTOMATIC_LIVELINESS_QOS</kind>
          <lease_duration><sec>DURATION_INFINITE_SEC</sec><nanosec>DURATION_INFINITE_NSEC</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED_OWNERSHIP_QOS</kind></ownership>
      </datawriter_qos>
    </qos_profile>

  </qos_library>
</dds>
