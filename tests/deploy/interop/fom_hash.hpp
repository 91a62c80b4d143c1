/*
 * fom_hash.hpp - the object model's hash, as every federate reports it.
 *
 * FederateStatus.fom_hash is the 64-bit FNV-1a of idl/lcac.idl's bytes as
 * stored (idl/README.md, "The FOM hash"); a federate that reports another
 * value makes every federate refuse it.  The build embeds the IDL's text
 * (federates/runtime/embed_fom.cmake) into this program too.
 */
#pragma once

#include <cstdint>

namespace lcac_interop {

/* FNV-1a 64 of the IDL text this program was built from. */
uint64_t fom_hash();

} // namespace lcac_interop
