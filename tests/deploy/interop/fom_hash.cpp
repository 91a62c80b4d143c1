/* fom_hash.cpp - FNV-1a 64 (basis 0xcbf29ce484222325, prime 0x100000001b3)
 * over the embedded idl/lcac.idl; see fom_hash.hpp. */
#include "fom_hash.hpp"

#include <cstddef>

extern "C" const char lcac_fom_text[];  // written by embed_fom.cmake
extern "C" const size_t lcac_fom_text_len;

namespace lcac_interop {

uint64_t fom_hash()
{
    uint64_t h = UINT64_C(0xcbf29ce484222325);
    for (size_t i = 0; i < lcac_fom_text_len; i++) {
        h ^= static_cast<uint64_t>(static_cast<unsigned char>(lcac_fom_text[i]));
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

} // namespace lcac_interop
