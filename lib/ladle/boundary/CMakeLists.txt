# sources of ladle/boundary are added here
