/* Placeholder: this module is being written. */
typedef int glint_placeholder_report;
