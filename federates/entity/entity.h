/*
 * entity.h - the entity view federate (lcac-entity): every craft's
 * CraftState(T) and OverlandForces(T) as an EntityState(T) (entity_state.h)
 * on the topic lcac_EntityState, every frame, for generic DDS tools and
 * other vendors' readers.  The federation's own topics of the craft are
 * exclusive-ownership topics (hot standby) that a reader with its vendor's
 * default QoS cannot match; this one takes the profile lcac::entity_view
 * (qos/lcac_qos.xml), which any reader that asks for reliability and
 * transient-local durability matches, and keeps each craft's last sample
 * for a reader that joins late.  No federate reads it; the recorder
 * records it.
 */
#ifndef LCAC_ENTITY_H
#define LCAC_ENTITY_H

#include <stddef.h>

#include "dis_options.h"
#include "fed.h"

/* The federate's life: join, open, every frame to the run's end, resign.
 * d: the identity the craft carry (the DIS gateway's options).  0, or -1
 * with a message in err. */
int lcac_entity_federate(const lcac_fed_options *o, const lcac_dis_options *d, char *err,
                         size_t err_size);

#endif
