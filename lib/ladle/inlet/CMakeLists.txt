# sources of ladle/inlet are added here
