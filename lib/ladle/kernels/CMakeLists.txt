# sources of ladle/kernels are added here
