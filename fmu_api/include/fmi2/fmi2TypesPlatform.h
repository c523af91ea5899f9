/*
 * FMI 2.0 platform types, written for telecosim from the text of the
 * Functional Mock-up Interface 2.0 standard, section 2.1.2 ("Platform
 * Dependent Definitions"). Usable from C and C++.
 */
#ifndef TELECOSIM_FMI2_TYPES_PLATFORM_H
#define TELECOSIM_FMI2_TYPES_PLATFORM_H

/* The standard's name for the type convention of this header: "default". */
#define fmi2TypesPlatform "default"

/* Opaque handles: an instance, the importer's environment, a saved state. */
typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;

/* Handle of a variable, unique per base type within one FMU. */
typedef unsigned int fmi2ValueReference;

typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

#endif /* TELECOSIM_FMI2_TYPES_PLATFORM_H */
