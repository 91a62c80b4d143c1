/*
 * asan_options.cpp - AddressSanitizer's defaults for the Fast DDS test
 * programs (linked into each).
 *
 * Debian 12's libfastrtps 2.9.1 deletes its statistics DataReader through
 * a base pointer of another size (AddressSanitizer: new-delete-type-
 * mismatch in StatisticsReaderImpl, inside the library, when the
 * participant is deleted).  Our sanitizer builds keep every other check;
 * only this one, which is the library's, is off by default here (an
 * ASAN_OPTIONS that names it still wins). */
#if defined(__SANITIZE_ADDRESS__)
#define LCAC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LCAC_ASAN 1
#endif
#endif
#ifdef LCAC_ASAN
extern "C" const char *__asan_default_options();
extern "C" const char *__asan_default_options()
{
    return "new_delete_type_mismatch=0";
}
#endif
